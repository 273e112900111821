# The sample game: the simulation on small levels built in the tests and on the sample level
# (unit), the binary end to end (tool), and in a window under Xvfb (window).
ink_add_test(game_tests
    SOURCES controller_test.cpp input_script_test.cpp level_geometry_test.cpp
            simulation_test.cpp style_override_test.cpp
    LIBS ink::game ink::levelgen ink::styles
    LABELS unit
    TIMEOUT 300)
