# A scenario that needs a plugin from a library that cannot be loaded
# (tests/bad_plugins/string_abi_mismatch), for cli.check_names_the_library_a_plugin_failed_in.
convection: other_string_abi
