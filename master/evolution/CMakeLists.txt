# NSGA-II library (issue 3) - see master/evolution/
