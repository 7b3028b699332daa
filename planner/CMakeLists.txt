vh_module(planner PUBLIC vh::par vh::world vh::motion vh::attention)
