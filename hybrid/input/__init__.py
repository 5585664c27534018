"""Input: what a user gives, read and checked before anything runs.

  case     case files (TOML) into typed settings, every key checked
  limits   the limits of each named quantity and the one-line error a bad value gets
"""
