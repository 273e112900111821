# The outline passes (styles/outline): hull width, the paper's crease and texture failure modes,
# per-object masking, on lavapipe with validation, through inkwell-render's own camera code.
ink_add_test(outline_render_tests
    SOURCES outline_harness.cpp hull_width_test.cpp crease_test.cpp mask_test.cpp ogre_test.cpp
    LIBS ink::render_tool ink::styles ink::test_support ink::test_corpus
    LABELS gpu
    TIMEOUT 900)

ink_add_test(outline_unit_tests
    SOURCES outline_unit_test.cpp
    LIBS ink::styles
    LABELS unit)
