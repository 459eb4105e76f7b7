valvesph_add_test(NAME test_report_unit LABEL unit
  SOURCES test_report_unit.cpp fixture_tree.cpp LIBS valvesph_reports)
valvesph_add_test(NAME test_report_stage LABEL integration TIMEOUT 240
  SOURCES test_report_stage.cpp fixture_tree.cpp LIBS valvesph_reports)
add_dependencies(test_report_stage valvesph-report valvesph-render)

# The browser test reads Chromium's screenshot with VTK's PNG reader.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOImage)
valvesph_add_test(NAME test_report_browser LABEL integration TIMEOUT 240
  SOURCES test_report_browser.cpp fixture_tree.cpp LIBS valvesph_reports ${VTK_LIBRARIES})
add_dependencies(test_report_browser valvesph-report valvesph-render)
