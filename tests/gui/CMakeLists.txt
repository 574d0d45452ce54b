# The operator window (docs/operator-window.md), driven under -platform offscreen.
include_directories(${PROJECT_SOURCE_DIR}/tests)  # support/: the suites' shared helpers

# The suites' one fixture (gui_fixture.h): the suite's set-up, the operator stations, dialogs
# answered, the event loop waited on. Built once for all of them.
add_library(nesy_gui_fixture STATIC gui_fixture.cpp gui_fixture.h)
target_include_directories(nesy_gui_fixture PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(nesy_gui_fixture PUBLIC nesyplan_widgets Qt6::Widgets Qt6::Test)
target_compile_definitions(nesy_gui_fixture PRIVATE
  NESY_TEST_DATA_DIR="${NESY_TEST_DATA_DIR}"
  NESY_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
nesy_set_warnings(nesy_gui_fixture)

nesy_add_qtest(tst_gui_main_window LABELS gui
  SOURCES tst_gui_main_window.cpp
  LIBS nesyplan_widgets nesy_gui_fixture Qt6::Widgets)
target_compile_definitions(tst_gui_main_window PRIVATE
  NESY_OPERATOR_PATH="$<TARGET_FILE:nesyplan-operator>"
  NESY_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/translations")
add_dependencies(tst_gui_main_window nesyplan-operator)

# The window over the real pipeline: the stages on the worker thread, the docks filled from
# the session, STOP, and the UI thread's responsiveness during a slow LLM call and a long
# search (a real HTTP server on 127.0.0.1).
nesy_add_qtest(tst_gui_pipeline LABELS gui
  SOURCES tst_gui_pipeline.cpp
  LIBS nesyplan_widgets nesy_gui_fixture nesy_http_test_server Qt6::Widgets)
# It measures the UI thread's event-loop gaps: alone, so a neighbouring suite's CPU use on a
# two-core CI machine is not what it measures.
set_tests_properties(tst_gui_pipeline PROPERTIES RUN_SERIAL TRUE)

# The Settings… dialog over core's registries and the shared pipeline builder (issue 9).
nesy_add_qtest(tst_gui_settings LABELS gui SOURCES tst_gui_settings.cpp LIBS nesyplan_widgets nesy_gui_fixture Qt6::Widgets)

# The camera dock on a real perception run of the stack scene: box hit-testing through the
# letterbox, rename/delete requests, masks, atoms lighting up boxes, and the live feed on
# its own thread (UI event-loop gaps measured; the rate is printed, never asserted).
nesy_add_qtest(tst_gui_camera_dock LABELS gui
  SOURCES tst_gui_camera_dock.cpp
  LIBS nesyplan_widgets nesy_gui_fixture Qt6::Widgets)

# The attempt history dock (issue 9): rows, the selected attempt's tabs, diff, revert and the
# pending feedback, from hand-made attempts and from a replanning round on the simulated LLM.
nesy_add_qtest(tst_gui_attempts LABELS gui SOURCES tst_gui_attempts.cpp LIBS nesyplan_widgets nesy_gui_fixture Qt6::Widgets)
target_include_directories(tst_gui_attempts PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The code editors: PDDL/program highlighting, diagnostic underlines and hover text, the live
# PDDL check while typing, the version diff, the diagnostics list's jump to a line.
nesy_add_qtest(tst_gui_code_editor LABELS gui
  SOURCES tst_gui_code_editor.cpp
  LIBS nesyplan_widgets nesy_gui_fixture Qt6::Widgets)

# Issue 9's bar: a whole session through the real window with mouse and keyboard, saved and
# reopened in a fresh window; unsaved-work prompt, autosave recovery, undo/redo, goal history.
nesy_add_qtest(tst_gui_operator_session LABELS gui
  SOURCES tst_gui_operator_session.cpp
  LIBS nesyplan_widgets nesy_gui_fixture Qt6::Widgets)
target_include_directories(tst_gui_operator_session PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The central 3D view (issue 9): frame geometry against core's kinematics, the orbit camera,
# dry-run playback over a simulated trace of the stack scene, and offscreen rendering (the
# 1280x720 frame time is printed, not asserted).
nesy_add_qtest(tst_gui_scene_view LABELS gui SOURCES tst_gui_scene_view.cpp LIBS nesyplan_widgets nesy_gui_fixture Qt6::Widgets)

# The Korean translation against the sources: lupdate over widgets/ and app/operator/ into a
# copy of translations/nesyplan_ko.ts (every tr() string has Korean), then the operator window
# and the Settings… dialog walked in Korean for visible text left in English.
nesy_add_qtest(tst_gui_translations LABELS gui
  SOURCES tst_gui_translations.cpp
  LIBS nesyplan_widgets nesy_gui_fixture Qt6::Widgets)
target_compile_definitions(tst_gui_translations PRIVATE NESY_LUPDATE_PATH="$<TARGET_FILE:Qt6::lupdate>")

# Finding 14's bar: in Korean (NeSyPlan's and Qt's qtbase_ko.qm) at 1280x720, the stack demo,
# the failures' messages and every dialog driven by input events, each step's visible text
# walked for English words (core's own text, PDDL and names excepted).
nesy_add_qtest(tst_gui_korean_walk LABELS gui
  SOURCES tst_gui_korean_walk.cpp
  LIBS nesyplan_widgets nesy_gui_fixture Qt6::Widgets)
target_include_directories(tst_gui_korean_walk PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The status bar's progress panel (issue 9, docs/operator-window.md): on its own (percentage, busy bar,
# elapsed time only while shown, Cancel by mouse and keyboard), then a long planner search in
# the real window cancelled with the panel's button.
nesy_add_qtest(tst_gui_progress LABELS gui SOURCES tst_gui_progress.cpp LIBS nesyplan_widgets nesy_gui_fixture Qt6::Widgets)

# The operator window dispatching to two simulated UR controllers on 127.0.0.1 (issue 10):
# the demo to the goal, a protective stop handed back for approval, STOP halting both arms.
nesy_add_qtest(tst_gui_ur_dispatch LABELS gui dispatch
  SOURCES tst_gui_ur_dispatch.cpp
  LIBS nesyplan_widgets nesy_gui_fixture nesy_fake_ur_controller Qt6::Widgets)
target_include_directories(tst_gui_ur_dispatch PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The operator window walked as an operator walks it: only input events on its widgets, the
# three demonstrations to "goal reached", STOP at every stage then carrying on, edit → live
# check → Edit → Plan, a second Dispatch, New / Save As / quit / reopen; after every step what
# is shown is compared with the core's state.
nesy_add_qtest(tst_gui_acceptance LABELS gui
  SOURCES tst_gui_acceptance.cpp
  LIBS nesyplan_widgets nesy_gui_fixture Qt6::Widgets)
target_include_directories(tst_gui_acceptance PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Each walk is a whole session: under the sanitizers one takes minutes, past Qt Test's 300 s
# per function (a hang guard, not an expectation).
set_tests_properties(tst_gui_acceptance PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=1200000")

# The window at 1280x720 and 1366x768 (docs/operator-window.md "Small screens"): its minimum
# size, the status bar inside, every dock usable, the editor's lines, the camera picture's
# height; the 3D caption over the scene; the camera tags apart; the stage keys, Enter in the
# goal field and the tab order.
nesy_add_qtest(tst_gui_layout LABELS gui
  SOURCES tst_gui_layout.cpp
  LIBS nesyplan_widgets nesy_gui_fixture Qt6::Widgets)
target_include_directories(tst_gui_layout PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(tst_gui_layout PRIVATE NESY_OPERATOR_PATH="$<TARGET_FILE:nesyplan-operator>")
add_dependencies(tst_gui_layout nesyplan-operator)

# Streamed LLM replies (issue 23): the reply visible in the attempt view before the stage is
# done and then the recorded one, STOP mid-stream (the time to idle printed), a broken stream,
# reasoning and unknown tokens, the Settings dialog's provider presets by the keyboard.
nesy_add_qtest(tst_gui_streaming LABELS gui
  SOURCES tst_gui_streaming.cpp
  LIBS nesyplan_widgets nesy_gui_fixture Qt6::Widgets)
target_include_directories(tst_gui_streaming PRIVATE ${PROJECT_SOURCE_DIR}/tests)
