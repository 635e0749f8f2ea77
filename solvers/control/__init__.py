"""Control of the variable-stiffness primary suspension: switching laws, the semi-active study, optimal
stiffness schedules in time, speed and curving (CasADi nlpsol), and their collocation."""
