# What `cmake --install` adds beside the programs' own install() rules (app/*/CMakeLists.txt),
# and the Debian package of `cpack -G DEB` (tests/package checks it).

if(TARGET musb-generate)
  install(TARGETS musb-generate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# The default home, where musb and the studio look for it (MUSB_INSTALL_FLOORPLANS).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/floorplans/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/musb-studio/floorplans
        FILES_MATCHING PATTERN "*.json" PATTERN "*.yaml" PATTERN "*.pgm" PATTERN "*.png")

set(CPACK_PACKAGE_NAME musb-studio)
set(CPACK_PACKAGE_VENDOR "M-USB Studio")
set(CPACK_PACKAGE_CONTACT "M-USB Studio maintainers <musb-studio@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
# The compiled-in data paths (MUSB_INSTALL_FLOORPLANS) follow CMAKE_INSTALL_PREFIX: package with
# the prefix they were built for (the preset "package" builds for /usr).
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_STRIP_FILES ON) # the programs without their debug information
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.invalid/musb-studio")
# Debian 12's own package names, listed rather than taken from dpkg-shlibdeps so that a build
# with sanitizers or from a non-Debian Qt still yields the dependencies of the Debian build.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libc6 (>= 2.34), libstdc++6 (>= 12), libgcc-s1, libqt6core6 (>= 6.4), libqt6gui6 (>= 6.4), libqt6widgets6 (>= 6.4), libqt6svg6 (>= 6.4), libqt6sql6 (>= 6.4), libqt6sql6-sqlite (>= 6.4), libqt6network6 (>= 6.4), libqt6websockets6 (>= 6.4), libqt6printsupport6 (>= 6.4), libical3 (>= 3.0), libqt6keychain1 (>= 0.13)")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libqt6sql6-psql, qt6-translations-l10n") # Qt's own dialogs in German
include(CPack)
