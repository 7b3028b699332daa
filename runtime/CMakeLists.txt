# pugixml (Debian libpugixml-dev) reads BML blocks (src/bml_parse.cpp).
find_package(pugixml REQUIRED)
vh_module(runtime PUBLIC vh::par vh::world vh::parser vh::motion vh::attention vh::planner vh::io
          PRIVATE vh::data pugixml::pugixml)
