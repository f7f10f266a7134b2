kitewake_add_plugin(ipopt SOURCES register.cpp ipopt_backend.cpp tnlp_adapter.cpp
  LIBRARIES PkgConfig::IPOPT fmt::fmt)
