# bench: the benchmark drivers behind `nesyplan bench`; only the CLI and tests link it.
# Each keeps the namespace of the floor it measures.
nesy_floor(NAME bench
  SOURCES
    bench_chart.cpp
    bench_report.cpp
    motion_benchmark.cpp
    parse_benchmark.cpp
    perception_benchmark.cpp
    replan_benchmark.cpp
    synthetic_problem.cpp
  FLOORS pipeline
  PUBLIC nlohmann_json::nlohmann_json opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs fmt::fmt
)
