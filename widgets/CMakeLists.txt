# nesyplan_widgets: the operator window's views and controllers (DESIGN.md §2). Qt Widgets on
# top of core's public headers; app/operator only parses arguments and wires it.
# Headers are included as "widgets/main_window.h", "widgets/docks/camera_dock.h", ...
add_library(nesyplan_widgets STATIC
  action_bar.cpp action_bar.h
  action_registry.cpp action_registry.h
  main_window.cpp main_window.h
  operator_controller.cpp operator_controller.h
  operator_status_bar.cpp operator_status_bar.h
  pipeline_controller.cpp pipeline_controller.h
  translation.cpp translation.h
  docks/attempts_dock.cpp docks/attempts_dock.h
  docks/camera_dock.cpp docks/camera_dock.h
  docks/diagnostics_dock.cpp docks/diagnostics_dock.h
  docks/domain_dock.cpp docks/domain_dock.h
  docks/goal_dock.cpp docks/goal_dock.h
  docks/plan_timeline_dock.cpp docks/plan_timeline_dock.h
  docks/problem_pddl_dock.cpp docks/problem_pddl_dock.h
  docks/program_dock.cpp docks/program_dock.h
  docks/scene_description_dock.cpp docks/scene_description_dock.h
  views/camera_frame_view.cpp views/camera_frame_view.h
  views/code_font.cpp views/code_font.h
  views/placeholder_view.cpp views/placeholder_view.h
  views/plan_timeline_view.cpp views/plan_timeline_view.h
  views/scene_view_placeholder.cpp views/scene_view_placeholder.h
)
set_target_properties(nesyplan_widgets PROPERTIES AUTOMOC ON)
target_include_directories(nesyplan_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nesyplan_widgets PUBLIC nesyplan_core Qt6::Widgets)
nesy_set_warnings(nesyplan_widgets)

# English source strings, Korean translation. The .qm is compiled into the library's
# resources under :/i18n, so the app and the GUI tests load the same translation.
# `cmake --build <dir> --target update_translations` refreshes the .ts from the sources.
qt_add_translations(nesyplan_widgets
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/nesyplan_ko.ts
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -locations none -no-obsolete -source-language en)
