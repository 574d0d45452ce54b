# nesyplan_widgets: the operator window's views and controllers (README "Layout"). Qt Widgets on
# top of core's public headers; app/operator only parses arguments and wires it.
# Headers are included as "widgets/main_window.h", "widgets/docks/camera_dock.h", ...
add_library(nesyplan_widgets STATIC
  action_bar.cpp action_bar.h
  action_registry.cpp action_registry.h
  captured_images.cpp captured_images.h
  live_camera_feed.cpp live_camera_feed.h
  main_window.cpp main_window.h
  operator_controller.cpp operator_controller.h
  operator_confirmations.cpp operator_confirmations.h
  operator_edits.cpp operator_edits.h
  operator_settings.cpp operator_settings.h
  operator_status_bar.cpp operator_status_bar.h
  stage_names.cpp stage_names.h
  pddl_live_checker.cpp pddl_live_checker.h
  pipeline_controller.cpp pipeline_controller.h
  reply_stream.cpp reply_stream.h
  progress_panel.cpp progress_panel.h
  session_document.cpp session_document.h
  settings_dialog.cpp settings_dialog.h
  translation.cpp translation.h
  docks/attempts_dock.cpp docks/attempts_dock.h
  docks/camera_dock.cpp docks/camera_dock.h
  docks/sections_dock.cpp docks/sections_dock.h
  docks/diagnostics_dock.cpp docks/diagnostics_dock.h
  docks/domain_dock.cpp docks/domain_dock.h
  docks/goal_dock.cpp docks/goal_dock.h
  docks/plan_timeline_dock.cpp docks/plan_timeline_dock.h
  docks/problem_pddl_dock.cpp docks/problem_pddl_dock.h
  docks/program_dock.cpp docks/program_dock.h
  docks/scene_description_dock.cpp docks/scene_description_dock.h
  models/attempts_model.cpp models/attempts_model.h
  views/attempt_detail_view.cpp views/attempt_detail_view.h
  views/camera_frame_view.cpp views/camera_frame_view.h
  views/elided_label.h
  views/camera_source_dialog.cpp views/camera_source_dialog.h
  views/code_font.cpp views/code_font.h
  views/perceived_atoms_view.cpp views/perceived_atoms_view.h
  views/placeholder_view.cpp views/placeholder_view.h
  views/plan_timeline_view.cpp views/plan_timeline_view.h
  views/playback_bar.cpp views/playback_bar.h
  views/scene_camera.cpp views/scene_camera.h
  views/scene_geometry.cpp views/scene_geometry.h
  views/scene_view_3d.cpp views/scene_view_3d.h
  views/triangle_renderer.cpp views/triangle_renderer.h
  views/text_diff_view.cpp views/text_diff_view.h
  views/code_editor.cpp views/code_editor.h
  views/highlight_format.cpp views/highlight_format.h
  views/pddl_highlighter.cpp views/pddl_highlighter.h
  views/program_highlighter.cpp views/program_highlighter.h
)
set_target_properties(nesyplan_widgets PROPERTIES AUTOMOC ON)
target_include_directories(nesyplan_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nesyplan_widgets PUBLIC nesyplan_core Qt6::Widgets)
nesy_set_warnings(nesyplan_widgets)
# The line diffs of views/text_diff_view (header-only dtl).
target_link_libraries(nesyplan_widgets PRIVATE nesy_dtl)
# The live PDDL check of widgets/pddl_live_checker runs on the thread pool.
target_link_libraries(nesyplan_widgets PRIVATE Qt6::Concurrent)

# English source strings, Korean translation. The .qm is compiled into the library's
# resources under :/i18n, so the app and the GUI tests load the same translation.
# `cmake --build <dir> --target update_translations` refreshes the .ts from the sources: this
# library's and app/operator's (its QCoreApplication::translate("nesyplan-operator", ...) calls
# load the same .qm). tests/gui/tst_gui_translations checks that every one is translated.
get_target_property(nesy_translated_sources nesyplan_widgets SOURCES)
file(GLOB nesy_operator_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/operator/*.cpp
     ${PROJECT_SOURCE_DIR}/app/operator/*.h)
qt_add_translations(nesyplan_widgets
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/nesyplan_ko.ts
  SOURCES ${nesy_translated_sources} ${nesy_operator_sources}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -locations none -no-obsolete -source-language en)
