# scripts/new-game's refusals and output (fast, no GPU), and the whole path a new team takes:
# install Inkwell into a temporary prefix, scaffold a game, build it against the package alone,
# run its tests and run it headless on the validation layer (docs/template.md).
ink_add_test(new_game_tests
    SOURCES new_game_test.cpp
    LIBS ink::test_corpus
    LABELS unit)

ink_add_test(install_tests
    SOURCES install_test.cpp
    LIBS ink::test_corpus PkgConfig::OIIO
    LABELS install
    TIMEOUT 1800)
target_compile_definitions(install_tests PRIVATE INK_CMAKE_COMMAND="${CMAKE_COMMAND}")
