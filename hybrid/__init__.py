"""The coupled ship and its tanks: a stage a subpackage, each using only the stages below it
(checked by import-linter, `[tool.importlinter]` in pyproject.toml). From the bottom:

  input       case files and the limits of every input            hybrid.input
  analysis    harmonic fits, settling, statistics, impacts, grids  hybrid.analysis
  figures     how each figure is drawn                             hybrid.figures
  hydro       hull, BEM database, radiation model                  hybrid.hydro
  model       ship, waves, sea states, tanks, the prepared case    hybrid.model
  timedomain  the coupling loop, its recorder and the run drivers  hybrid.timedomain
  studies     sweeps, provenance, curves, compare, sea states      hybrid.studies
  collision   seed 000's ship-ship collisions with sloshing        hybrid.collision
  cli, arguments   the `hybrid` command line

What each hands to the next: input a Case; hydro an irf.HydroDatabase and a RadiationModel;
model a Setup (ship, tanks, free modes); timedomain a run record (hybrid.timedomain.results)
and its HDF5 history; studies the records of many runs, read back by their provenance, as
curves and tables; the figures draw any of them.
"""
