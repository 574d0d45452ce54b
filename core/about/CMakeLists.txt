# about: the build (versions, resource folder) as every floor may ask about it.
nesy_floor(NAME about
  SOURCES
    build_info.cpp
    resource_path.cpp
  PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen opencv_core fcl
)
# build_info.cpp reports the versions of the libraries the build used, from their headers.
target_include_directories(nesyplan_about SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS} ${CURL_INCLUDE_DIRS})
target_compile_definitions(nesyplan_about PRIVATE
  NESY_SOURCE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
  NESY_INSTALLED_RESOURCE_DIR="${CMAKE_INSTALL_PREFIX}/share/nesyplan"
  NESY_ASSIMP_VERSION="${assimp_VERSION}")
