vh_module(par PUBLIC vh::base nlohmann_json::nlohmann_json PRIVATE vh::data)
