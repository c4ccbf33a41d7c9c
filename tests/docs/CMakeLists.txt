# Every docs/ file that code, scripts and the README name exists, and no
# reference points outside the repository; the second test plants a
# dangling reference and checks that the first check catches it.
add_test(NAME doc_references_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_references.sh ${PROJECT_SOURCE_DIR})
add_test(NAME doc_references_fails_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_references_fails_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(doc_references_test doc_references_fails_test PROPERTIES LABELS unit TIMEOUT 120)
