# One library per part; data flows config -> engine -> samplers -> outputs.
add_subdirectory(core)
add_subdirectory(theory)
add_subdirectory(forcing)
add_subdirectory(engine)
add_subdirectory(measure)
add_subdirectory(io)
add_subdirectory(run)
add_subdirectory(sweep)
add_subdirectory(dsmc)
add_subdirectory(cli)
# The public C++ API: grangas::grangas, installed headers, the CMake package (docs/cpp_api.md).
add_subdirectory(api)
