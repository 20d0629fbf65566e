"""Classical baselines: gain/cost matrices, exact assignment, OMPL paths, CasADi tracking."""
