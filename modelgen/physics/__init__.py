"""The physics the derivation is made of: frames and small angles, creep laws, wheel/rail contact and its
regimes, the wheelset's balances, closed-form profiles, the track's inputs, and the force elements (the
thesis's primary suspension among them) whose generalised forces follow from one kinematics by virtual work."""
