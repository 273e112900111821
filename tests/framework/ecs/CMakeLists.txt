ink_add_test(ecs_tests
    SOURCES
        entity_test.cpp
        component_test.cpp
        view_test.cpp
        iteration_test.cpp
        resource_event_hook_test.cpp
        change_tracking_test.cpp
        schedule_test.cpp
    LIBS ink::ecs
    LABELS unit)
