"""The physics the derivation is made of: frames and small angles, creep laws, wheel/rail contact, the
wheelset's balances, closed-form profiles, the track's inputs, force elements and the thesis's suspension."""
