# Warnings are errors in our own code. Applied per target, so third-party headers
# (included as SYSTEM) never break the build.
function(nesy_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # g++ 12 at -O2/-O3 reports std::string's own operator+ as overlapping memcpy
    # (GCC bug 105329, fixed in 13): a false positive inside libstdc++, not our code.
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(NESY_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # With -fsanitize=address, g++ 12 reports std::regex's own std::function members as
    # maybe-uninitialized (sanitizer instrumentation defeats its flow analysis; GCC's
    # documentation warns of such false positives). The normal builds keep the warning.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()
