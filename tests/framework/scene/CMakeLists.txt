ink_add_test(scene_tests
    SOURCES
        components_test.cpp
        hierarchy_test.cpp
        transform_system_test.cpp
    LIBS ink::scene
    LABELS unit)
