kitewake_add_plugin(nlopt SOURCES register.cpp nlopt_backend.cpp LIBRARIES PkgConfig::NLOPT fmt::fmt)
