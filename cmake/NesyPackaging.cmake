# Install rules and the Debian package (docs/packaging.md): the two executables, resources/
# as share/nesyplan, the desktop entry, the icon (SVG and PNGs rendered from it), the MIME
# type of *.nesy sessions; `cpack -G DEB` in the build folder writes nesyplan_<version>_<arch>.deb.
#
# Included before core/: the installed resource folder core compiles in
# (NESY_INSTALLED_RESOURCE_DIR = <prefix>/share/nesyplan) must be where the package puts it.
# A Debian package installs under /usr, so /usr is the default prefix here; the package is
# built for the configured prefix, whatever it is, so binaries and resources always agree.
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX /usr CACHE PATH "Install prefix (the .deb installs here)" FORCE)
endif()
include(GNUInstallDirs)

set(NESY_ICON_SVG ${PROJECT_SOURCE_DIR}/resources/icons/nesyplan.svg)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/ DESTINATION ${CMAKE_INSTALL_DATADIR}/nesyplan)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/nesyplan-session.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)

# The executables exist only once app/ has been read: install them at the end of the top level.
function(_nesy_install_targets)
  install(TARGETS nesyplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(TARGET nesyplan-operator)
    install(TARGETS nesyplan-operator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL _nesy_install_targets)

if(NESY_BUILD_GUI)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/nesyplan-operator.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${NESY_ICON_SVG} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

  # The fixed sizes the hicolor theme wants for menus and docks, rendered from the SVG by
  # Qt Svg at build time (no rsvg/inkscape needed).
  add_executable(nesyplan-render-icon ${PROJECT_SOURCE_DIR}/packaging/render_icon.cpp)
  target_link_libraries(nesyplan-render-icon PRIVATE Qt6::Gui Qt6::Svg)
  nesy_set_warnings(nesyplan-render-icon)
  set(_nesy_icon_pngs)
  foreach(size 48 128 256)
    set(png ${PROJECT_BINARY_DIR}/icons/${size}x${size}/nesyplan.png)
    add_custom_command(OUTPUT ${png}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/icons/${size}x${size}
      COMMAND nesyplan-render-icon ${NESY_ICON_SVG} ${png} ${size}
      DEPENDS nesyplan-render-icon ${NESY_ICON_SVG}
      COMMENT "Rendering the ${size}x${size} icon"
      VERBATIM)
    list(APPEND _nesy_icon_pngs ${png})
    install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  endforeach()
  add_custom_target(nesyplan-icons ALL DEPENDS ${_nesy_icon_pngs})
endif()

# The Debian package. Depends: dpkg-shlibdeps (dpkg-dev) reads the binaries' linked
# libraries; what core opens at run time (platform/shared_library.h) or Qt loads as a plugin
# is not linked, so it is named here.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME nesyplan)
set(CPACK_PACKAGE_VENDOR "NeSyPlan")
set(CPACK_PACKAGE_CONTACT "NeSyPlan developers <nesyplan@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
    "NeSyPlan is an operator station for LLM-assisted robot task planning at a cell with two\n"
    "UR5e arms and an RGB-D camera. A multimodal LLM describes the scene and writes a PDDL\n"
    "problem, a symbolic planner solves it, the LLM turns the plan into a robot program that\n"
    "is dry-run with real motion planning and, once approved, executed. Every failure is fed\n"
    "back to the LLM and the stage repeated.\n"
    "\n"
    "This package holds the operator window (nesyplan-operator), the command line\n"
    "(nesyplan), the blocks-world domain, the cell's scenes, the prompts and the robot model.\n"
    "The simulated LLM and the simulated cell work without any network or hardware.")
string(REPLACE ";" "" CPACK_PACKAGE_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# libcurl.so.4 (the HTTP LLM backend), libcrypto.so.3 (cassette fingerprints): opened on
# first use. libqt6svg6: the SVG icon engine plugin the window icon needs.
set(_nesy_depends "libcurl4 (>= 7.88), libssl3")
if(NESY_BUILD_GUI)
  string(APPEND _nesy_depends ", libqt6svg6")
  # The Korean user interface: its font, and Qt's own strings in Korean (the unsaved-changes
  # box's Save/Discard/Cancel, the file dialogs, the editors' context menus).
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-nanum, qt6-translations-l10n")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${_nesy_depends}")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
