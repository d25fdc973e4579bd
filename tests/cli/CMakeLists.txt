# The `cutaway` CLI end to end: exit codes, messages, JSON schema, no partial outputs.
cw_add_gtest(test_cli SOURCES test_cli.cxx LIBS cwio nlohmann_json::nlohmann_json LABELS cli)
target_compile_definitions(test_cli PRIVATE CUTAWAY_EXE="$<TARGET_FILE:cutaway>")
add_dependencies(test_cli cutaway)
cw_add_gtest(test_cli_scissor SOURCES test_cli_scissor.cxx LIBS cwio cwscissors nlohmann_json::nlohmann_json LABELS cli)
target_compile_definitions(test_cli_scissor PRIVATE CUTAWAY_EXE="$<TARGET_FILE:cutaway>")
add_dependencies(test_cli_scissor cutaway)
