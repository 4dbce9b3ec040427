# Docs tier: what docs/ says is checked against the code and the shared contract.
add_executable(lightlab_docs_tests exercise_format_doc_test.cpp lesson_format_doc_test.cpp scene_format_doc_test.cpp)
target_link_libraries(lightlab_docs_tests PRIVATE LightLab::Core GTest::gtest_main lightlab_warnings)
target_compile_definitions(lightlab_docs_tests PRIVATE LIGHTLAB_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
gtest_discover_tests(lightlab_docs_tests PROPERTIES LABELS docs)

# docs/scene-contract.md is a copy of the contract shared beside the checkout
# (../shared/scene-contract.md); skipped where that folder is absent.
add_test(NAME docs.SceneContractIsTheSharedOne
  COMMAND ${CMAKE_COMMAND} -DORIGINAL=${PROJECT_SOURCE_DIR}/../shared/scene-contract.md
          -DCOPY=${PROJECT_SOURCE_DIR}/docs/scene-contract.md -P ${PROJECT_SOURCE_DIR}/cmake/CheckSameFile.cmake)
set_tests_properties(docs.SceneContractIsTheSharedOne PROPERTIES LABELS docs SKIP_REGULAR_EXPRESSION "SKIPPED:")
