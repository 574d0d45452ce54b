# The operator window (DESIGN.md §6), driven under -platform offscreen.
nesy_add_qtest(tst_gui_main_window LABELS gui
  SOURCES tst_gui_main_window.cpp
  LIBS nesyplan_widgets Qt6::Widgets)
target_compile_definitions(tst_gui_main_window PRIVATE
  NESY_OPERATOR_PATH="$<TARGET_FILE:nesyplan-operator>"
  NESY_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/translations")
add_dependencies(tst_gui_main_window nesyplan-operator)

# The window over the real pipeline: the stages on the worker thread, the docks filled from
# the session, STOP, and the UI thread's responsiveness during a slow LLM call and a long
# search (a real HTTP server on 127.0.0.1).
nesy_add_qtest(tst_gui_pipeline LABELS gui
  SOURCES tst_gui_pipeline.cpp
  LIBS nesyplan_widgets nesy_http_test_server Qt6::Widgets)
