"""Studies: many runs as one answer, resumable and with their provenance.

  provenance  what made a stored result (case, database, parameters, solver), as a key
  sweep       sets of runs on processes or Dask, each result file read back when still valid
  curves      an RAO curve on a frequency grid, whichever way it is made
  compare     `hybrid compare`: each filling's RAO four ways, with the grid study's distance
  sea         a sea state's design answers over its realisations
  failures    how a command ends: exit codes and the one line each failure prints
"""
