€  cmpc: {consensus_steps: 8, horizon_steps: 24}
  "*": {guidance_samples: 100}
  tracker: {lookahead: 2.0}
