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

# No English a user reads left outside the catalogs in app/ui and app/viewer:
# the literals handed straight to what draws or says text (Python 3 and
# xgettext, scripts/install-deps.sh); and that the check finds a new one.
add_test(NAME translations.NoEnglishLiteralOutsideTheCatalogs
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-untranslated.sh)
add_test(NAME translations.AnUntranslatedLiteralIsFound
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/untranslated_literal_is_found.sh)
set_tests_properties(translations.NoEnglishLiteralOutsideTheCatalogs translations.AnUntranslatedLiteralIsFound
  PROPERTIES LABELS translations)
