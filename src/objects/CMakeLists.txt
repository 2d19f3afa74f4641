# Nano-objects on the substrate: the scene, its files, detection in a scan
# (docs/objects.md).
find_package(tomlplusplus REQUIRED)
telenano_add_module(NAME objects DEPS telenano::surface telenano::physics nlohmann_json::nlohmann_json
                    PRIVATE_DEPS tomlplusplus::tomlplusplus fmt::fmt)
