name: unknown_key
duraton_s: 5
