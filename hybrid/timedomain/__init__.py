"""The time domain: the coupled ship and tanks advanced step by step, and the run drivers.

  simulate     the coupling loop and the run's recorder (HDF5 as it goes)
  runs         one regular-wave run (until it has its answer), one irregular or sea-state run
  results      run records: what a finished run gives, saved and read back
  frames       pictures of the VOF sections kept while a run goes
  tankrun      `hybrid tank`: one vof2d tank under a prescribed motion
  design_wave  the response through the most likely wave to give a maximum
"""
