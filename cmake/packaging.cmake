# Install rules beyond the executable (app/CMakeLists.txt installs that) and the Debian package.
#   cmake --build build/release && (cd build/release && cpack -G DEB)
# Translations are compiled into the executable (see translations/), so nothing else to install.
include(GNUInstallDirs)

install(FILES ${PROJECT_SOURCE_DIR}/resources/accelcal.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/accelcal.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/README.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_PACKAGE_NAME accelcal)
set(CPACK_PACKAGE_VENDOR "AccelCal")
set(CPACK_PACKAGE_CONTACT "AccelCal maintainers <maintainers@accelcal.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://github.com/accelcal/accelcal")
# The synopsis is CPACK_PACKAGE_DESCRIPTION_SUMMARY; this is the extended description.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Fits the error model of a three-axis MEMS accelerometer (scale, misalignment, bias, cross-product and quadratic terms) from slow slides along a rail measured with a caliper and from static poses, says what the trials do not determine, verifies against a 2-DOF table or an MLP, and writes a PDF certificate and a C header for firmware. Graphical application and command-line verbs (accelcal --help).")
# dpkg-shlibdeps (dpkg-dev) finds the libraries the executable links with their minimum
# versions (libqt6core6, libqt6gui6, libqt6widgets6, libqt6serialport6, libqt6charts6, libc6,
# libstdc++6, ...). Qt loads its platform plugins (xcb, wayland, offscreen) at run time, which
# shlibdeps cannot see: qt6-qpa-plugins is named explicitly.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins (>= 6.4)")
# Persian and Latin glyphs for the PDF certificate and the window; Qt's own translations (file
# dialogs, message box buttons), loaded when present (ui/i18n).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-dejavu-core, qt6-translations-l10n")
set(CPACK_GENERATOR DEB)
include(CPack)
