# perception: frames, detectors (colour, HTTP), lifting detections onto the table, the simulated camera.
nesy_floor(NAME perception
  SOURCES
    camera_geometry.cpp
    colour_detector.cpp
    colour_table.cpp
    detector_query.cpp
    frame.cpp
    frame_files.cpp
    frame_sources.cpp
    glyph_reader.cpp
    grasp.cpp
    http_detector.cpp
    http_detector_wire.cpp
    http_post.cpp
    lifting.cpp
    perceived_atoms.cpp
    rle.cpp
    sim_camera.cpp
    simulated_source.cpp
    video_source.cpp
  FLOORS about pddl platform world
  PUBLIC opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs opencv_videoio absl::strings fmt::fmt nlohmann_json::nlohmann_json
)
