"""The built-in study kinds, one package each (settings, checks, cases, analysis, report); see vdstudy.registry."""
