"""The vehicle's dynamics: equilibrium and eigen-analysis, linear critical speed, simulation, the nonlinear
methods (thesis, ramp), saltation and limit-cycle continuation."""
