# A misspelt key: every case is checked before any runs (exit 2).
base: optimize_small_ipopt.yaml
vary:
  dynamics.wind_sped: [10, 12]
