"""Hydrodynamics of the hull: the frequency-domain database and the radiation model built on it.

  hull           the parametric stadium hull
  bem            the hull through Capytaine into an irf.HydroDatabase, cached next to the case
  database_file  a case's own database from another tool ([bem] database), checked against the case
  coefficients   the database's coefficients at any frequency (cubic splines), refused outside it
  radiation      K(t), A(inf) and their diagnostics (irf)
"""
