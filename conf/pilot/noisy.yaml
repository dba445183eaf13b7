# The noisy pilot: the optimal pilot's action corrupted by `noise`.
#   reddy:   Reddy et al.'s two independent corruptions, main engine flipped with p=noise_prob, steering switched
#            with p=noise_prob (discrete tasks only). Source: Reddy's public notebook (noise_prob=0.15, the discrete lander's).
#   uniform: a uniform random action of the task's space with p=noise_prob (Yoneda et al.'s diffusion copilot: 0.3 on
#            the continuous lander, 0.6 on the reacher).
# A task's conf/env/<task>.yaml lists its defaults under pilot_settings; pilot.noise=... and pilot.noise_prob=... override them.
name: noisy
noise: ${oc.select:env.pilot_settings.noise,reddy}
noise_prob: ${oc.select:env.pilot_settings.noise_prob,0.15}
base: optimal        # the pilot it corrupts
