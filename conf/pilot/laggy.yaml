# Reddy et al.'s laggy pilot: repeats its previous action with p=lag_prob, else asks the optimal pilot.
# Source: Reddy's public notebook (lag_prob=0.8, the discrete lander's); AvE and the diffusion copilot use 0.85, the
# default of the tasks whose conf/env/<task>.yaml lists it under pilot_settings (pilot.lag_prob=... overrides it).
name: laggy
lag_prob: ${oc.select:env.pilot_settings.lag_prob,0.8}
base: optimal        # the pilot it corrupts
