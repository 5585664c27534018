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

Words that name more than one thing here, and which is meant where:

  heading    the direction the waves travel to, deg (90 beam, 180 head; `--heading`, heading_deg)
  plane      the plane a VOF section lies in, which the heading picks (hybrid.model.setup.
             plane_for_heading): transverse for beam seas (sway, heave, roll), longitudinal for
             head seas (surge, heave, pitch)
  seas       a figure's or table's heading in words: beam, head
  tank       (1) a case's [[tanks]] entry, its box and liquid (hybrid.input.case.TankSpec);
             (2) that box at a filling, placed in the ship (hybrid.model.tanks.TankGeometry);
             (3) a tank model driven by the ship (hybrid.model.tanks.TankModel: rigid, linear,
             vof); (4) a vof2d.Tank, the 2D section a VOF model advances, which `hybrid tank`
             also runs alone under a prescribed motion from a tank case (TANK.toml)
  spec       (1) TankSpec, a tank as the case file gives it; (2) RunSpec, one regular-wave run;
             (3) MultisineSpec, one multisine run; (4) SeaStateSpec, one realisation of a sea
             state: (2)-(4) are the sweeps' units of work (hybrid.studies.sweep), each with its
             key, its provenance and its variant; (5) the dict `hybrid tank` reads its tank
             case into (hybrid.timedomain.tankrun.load_tank_case)
  variant    which model of the tanks a run uses and how: tank model, filling, the linear tanks'
             damping ratio, the ship's roll damping ratio, the VOF grid and sub-step limit; one
             frozen record (hybrid.model.variant.Variant) from the flags to Setup.for_variant,
             a spec's `variant`, a Setup's `variant`
"""
