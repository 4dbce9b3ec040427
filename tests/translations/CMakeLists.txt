# The translations (issue 24): the shipped catalogs against the template,
# and the template against the sources.
add_executable(lightlab_translation_tests catalogs_test.cpp builtin_texts_test.cpp)
target_link_libraries(lightlab_translation_tests PRIVATE LightLab::Core GTest::gtest_main lightlab_warnings)
target_compile_definitions(lightlab_translation_tests PRIVATE LIGHTLAB_PO_DIR="${PROJECT_SOURCE_DIR}/po")
gtest_discover_tests(lightlab_translation_tests PROPERTIES LABELS translations)

# Extracting the messages from the sources gives the committed po/lightlab.pot
# (Debian's gettext: scripts/install-deps.sh installs it), and msgfmt --check
# accepts every catalog.
add_test(NAME translations.TemplateIsWhatTheSourcesGive
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/update-translations.sh --check)
set_tests_properties(translations.TemplateIsWhatTheSourcesGive PROPERTIES LABELS translations)
