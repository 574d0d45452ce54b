# The Debian package: built with cpack into a temporary folder, its contents and control
# fields checked, and the programs in it run from an extracted copy (check_package.sh).

# The resource folder core compiles in must be the one the package fills.
get_target_property(_nesy_core_definitions nesyplan_about COMPILE_DEFINITIONS)
list(FILTER _nesy_core_definitions INCLUDE REGEX "^NESY_INSTALLED_RESOURCE_DIR=")
string(REGEX REPLACE "^NESY_INSTALLED_RESOURCE_DIR=\"?([^\"]*)\"?$" "\\1" _nesy_installed_resources
       "${_nesy_core_definitions}")

add_test(NAME packaging_deb
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_package.sh ${PROJECT_BINARY_DIR} ${CPACK_PACKAGING_INSTALL_PREFIX}
                 ${_nesy_installed_resources})
set_tests_properties(packaging_deb PROPERTIES LABELS packaging TIMEOUT 180 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
