vh_module(par PUBLIC nlohmann_json::nlohmann_json PRIVATE vh::data)
