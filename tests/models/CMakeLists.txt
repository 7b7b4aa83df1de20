# tests/models: closed forms, conservation laws, convergence and agreement of the analytical models.
quadsim_unit_tests(models quadsim_models)
