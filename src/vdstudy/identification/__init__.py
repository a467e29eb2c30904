"""Study kind identification: bounded least squares of model factors against measured values."""
