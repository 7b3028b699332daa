vh_module(runtime PUBLIC vh::par vh::world vh::parser vh::motion vh::attention vh::planner vh::io
          PRIVATE vh::data)
