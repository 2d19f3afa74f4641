telenano_add_module(NAME physics DEPS telenano::core nlohmann_json::nlohmann_json)
