"""The model: the ship, the waves and the tanks, and a case made ready to run.

  ship       the Cummins equation and its fixed-step integrator
  waves      regular and irregular incident waves and their excitation forces
  seastate   a sea state's spectrum and its realisations
  tanks      the tank models behind one interface: none, rigid, linear, vof (a vof2d section)
  variant    which model of the tanks and how (model, fill, damping ratios, VOF grid): one record
  setup      a case made ready: the ship for a tank model, its tanks, its free modes
  frequency  the coupled frequency-domain solution (linear tanks as added mass)
"""
