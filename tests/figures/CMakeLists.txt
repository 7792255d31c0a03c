# CI smoke run of the paper figures: the campaigns/paper/smoke/ campaigns through
# `ttlsim campaign run`, then scripts/make_figures.py and scripts/reproduction_report.py.
add_test(NAME figures_smoke
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh $<TARGET_FILE:ttlsim> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set_tests_properties(figures_smoke PROPERTIES LABELS "figures" TIMEOUT 600)
