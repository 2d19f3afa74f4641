# The slave speaks the controller's command and sensor types (control/teleop_types.hpp)
# and applies eq. 10 locally with control::pd_stage_force.
# It pushes the nano-objects of the objects module (docs/slave.md, "Objects"),
# and images its world with the imaging module (docs/imaging.md, "Scanning").
telenano_add_module(NAME slave DEPS nlohmann_json::nlohmann_json telenano::physics telenano::surface telenano::control telenano::objects
                    telenano::imaging)
