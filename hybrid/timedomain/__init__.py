"""The time domain: the coupled ship and tanks advanced step by step, and the run drivers.

  coupled      the coupled model: ship and tanks, one coupling step at a time
  simulation   a model run with stop rules (duration, answered, blow-up), writers and progress
  history      the one writer of time histories on named dimensions (HDF5 that xarray opens)
  recorded     what a coupled run records, a row per step, and its writer (RunRecorder)
  runs         one regular-wave run (until it has its answer), one irregular or sea-state run
  results      run records: what a finished run gives, saved and read back
  frames       pictures of the VOF sections kept while a run goes
  tankrun      `hybrid tank`: one vof2d tank under a prescribed motion
  design_wave  the response through the most likely wave to give a maximum
"""
