"""The Drake model of a vehicle: plant, kinematics, force system, statics and channels."""
