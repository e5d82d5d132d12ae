# app/package: what installing adds beyond the programs and the data (docs/install.md):
# man pages (help2man, from each program's --help), the desktop entry and its icon, the
# Debian copyright and changelog, and the .deb's settings (cpack -G DEB, tools/package).
find_program(HELP2MAN help2man REQUIRED)
set(RS_MAN ${CMAKE_BINARY_DIR}/man)
add_custom_command(OUTPUT ${RS_MAN}/rasterstep.1.gz ${RS_MAN}/rasterstep-cli.1.gz
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/manpages.sh $<TARGET_FILE:rasterstep> $<TARGET_FILE:rasterstep-cli> ${RS_MAN}
  DEPENDS rasterstep rasterstep-cli ${CMAKE_CURRENT_SOURCE_DIR}/manpages.sh
  COMMENT "man pages from --help (help2man)")
add_custom_target(rs_manpages ALL DEPENDS ${RS_MAN}/rasterstep.1.gz ${RS_MAN}/rasterstep-cli.1.gz)
install(FILES ${RS_MAN}/rasterstep.1.gz ${RS_MAN}/rasterstep-cli.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

install(FILES rasterstep.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES rasterstep.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps)
install(FILES copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Debian's changelog for a native package: this version, built from this commit.
string(TIMESTAMP RS_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
set(RS_CHANGELOG ${CMAKE_BINARY_DIR}/changelog)
file(WRITE ${RS_CHANGELOG}
"rasterstep (${PROJECT_VERSION}) unstable; urgency=medium

  * rasterstep ${PROJECT_VERSION}: see /usr/share/doc/rasterstep/README.md.

 -- rasterstep developers <rasterstep@users.noreply.github.com>  ${RS_DATE}
")
add_custom_command(OUTPUT ${RS_CHANGELOG}.gz COMMAND gzip -9n -c ${RS_CHANGELOG} > ${RS_CHANGELOG}.gz
                   DEPENDS ${RS_CHANGELOG})
add_custom_target(rs_changelog ALL DEPENDS ${RS_CHANGELOG}.gz)
install(FILES ${RS_CHANGELOG}.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The .deb: its dependencies are Debian 12's packages that hold the libraries the
# programs link, found by dpkg-shlibdeps; stripped; installed under /usr.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rasterstep)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "rasterstep developers <rasterstep@users.noreply.github.com>")
set(CPACK_DEBIAN_PACKAGE_SECTION education)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "step-through visualizer of the classic rendering pipeline")
# (The summary is the synopsis line; CPack indents each line below it and writes "." as is.)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "rasterstep animates each algorithm of a course unit on rendering, stage by
stage: shading models, flat, Gouraud and Phong shading, the scan-line tiler,
texture mapping and its stepping, projected shadows and the shadow buffer, and
the u-v-n camera, with eleven lessons, questions and switches that break a
method on purpose. Every pixel can be explained, and every method is measured
for speed and accuracy and checked against OpenGL (Mesa).
.
This package holds the window app (rasterstep), the command-line tool
(rasterstep-cli), the lessons and the example scenes.")
include(CPack)
