# Soak: 20 000 changing frames headless, memory flat, no GL errors.
add_executable(lightlab_soak_test soak_test.cpp)
target_link_libraries(lightlab_soak_test PRIVATE lightlab_app_lib lightlab_warnings)
add_test(NAME soak.TwentyThousandChangingFramesKeepMemoryFlat COMMAND lightlab_soak_test --frames 20000)
set_tests_properties(soak.TwentyThousandChangingFramesKeepMemoryFlat PROPERTIES LABELS soak TIMEOUT 600)
