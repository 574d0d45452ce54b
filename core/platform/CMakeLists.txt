# platform: what talks to the operating system: files written atomically, subprocesses, shared
# libraries loaded on demand, libcurl transfers, PNG, process memory.
nesy_floor(NAME platform
  SOURCES
    atomic_write.cpp
    curl_library.cpp
    curl_transfer.cpp
    http_error_body.cpp
    http_retry.cpp
    png_decoder.cpp
    png_encoder.cpp
    process_memory.cpp
    shared_library.cpp
    subprocess.cpp
    terminal_text.cpp
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE PNG::PNG fmt::fmt ${CMAKE_DL_LIBS}
)
# libcurl and libcrypto: headers only. The libraries are loaded on first use
# (platform/shared_library.h): linked, they cost every process start ~20 ms.
target_include_directories(nesyplan_platform SYSTEM PUBLIC ${CURL_INCLUDE_DIRS} ${OPENSSL_INCLUDE_DIR})
