# Thin mains: hsmc-cli (headless runs) and hsmc-lab (the GUI).
qt_add_executable(hsmc-cli cli/main.cpp cli/CliCommands.h cli/CliCommands.cpp cli/DeviceStreamBuf.h)
target_link_libraries(hsmc-cli PRIVATE hsmc_core hsmc_io Qt6::Core)
target_compile_definitions(hsmc-cli PRIVATE HSMC_VERSION="${PROJECT_VERSION}")
hsmc_warnings(hsmc-cli)
