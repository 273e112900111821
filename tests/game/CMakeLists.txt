# The sample game: the simulation on small levels built in the tests and on the sample level
# (unit), the binary end to end (tool), and in a window under Xvfb (window).
ink_add_test(game_tests
    SOURCES controller_test.cpp input_script_test.cpp level_geometry_test.cpp
            param_panel_test.cpp pick_test.cpp simulation_test.cpp style_override_test.cpp
    LIBS ink::game ink::levelgen ink::styles
    LABELS unit
    TIMEOUT 300)

ink_add_test(game_tool_tests
    SOURCES game_tool_test.cpp
    LIBS ink::game_sim ink::levelgen ink::test_corpus PkgConfig::OIIO
    LABELS tool
    TIMEOUT 600)
add_dependencies(game_tool_tests inkwell-game inkwell-levelgen)

ink_add_test(game_window_tests
    SOURCES game_window_test.cpp
    LIBS ink::platform ink::test_corpus
    LABELS window
    TIMEOUT 600)
add_dependencies(game_window_tests inkwell-game)
