# The studio in German: the catalogue complete (lupdate + lrelease), every user string through
# tr(), and the window in German from the system's locale or the preference.
musb_add_test(tst_language SOURCES tst_language.cpp LIBS musb_ui)
add_test(NAME tst_language_lang_de COMMAND tst_language systemLocaleIsTheDefault)
set_tests_properties(tst_language_lang_de PROPERTIES ENVIRONMENT
  "QT_QPA_PLATFORM=offscreen;LANG=de_DE.UTF-8;LC_ALL=;LC_MESSAGES=;LANGUAGE=;MUSB_TEST_SYSTEM_LANGUAGE=de")

find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
musb_add_test(tst_translations SOURCES tst_translations.cpp LIBS Qt6::Core)
target_compile_definitions(tst_translations PRIVATE
  MUSB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MUSB_LUPDATE="$<TARGET_FILE:Qt6::lupdate>" MUSB_LRELEASE="$<TARGET_FILE:Qt6::lrelease>")

# Everything a German user sees, on screen and in the exports, is German (issue 29, item 5).
musb_add_test(tst_german SOURCES tst_german.cpp LIBS musb_ui TIMEOUT 120)
target_compile_definitions(tst_german PRIVATE MUSB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
