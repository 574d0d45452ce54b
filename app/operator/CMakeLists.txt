# nesyplan-operator: the operator window. Thin: parse arguments, load the translation, show
# the window from nesyplan_widgets (README "Layout", §5).
add_executable(nesyplan-operator
  main.cpp
  operator_options.cpp operator_options.h
  screenshot.cpp screenshot.h
)
set_target_properties(nesyplan-operator PROPERTIES AUTOMOC ON)
target_include_directories(nesyplan-operator PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(nesyplan-operator PRIVATE nesyplan_widgets nesyplan_core Qt6::Widgets)
nesy_set_warnings(nesyplan-operator)
# The window icon, :/icons/nesyplan.svg (the same file the desktop entry's icon is installed from).
qt_add_resources(nesyplan-operator operator_icons PREFIX /icons BASE ${PROJECT_SOURCE_DIR}/resources/icons
                 FILES ${PROJECT_SOURCE_DIR}/resources/icons/nesyplan.svg)
