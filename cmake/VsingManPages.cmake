# SPDX-License-Identifier: GPL-3.0-or-later
# The manual pages (man vsing, man vsing-servo, ...), generated at build time from the built program's own
# --help by help2man (vsing_man_pages.cmake), so that they never disagree with the options. Target vsing_man
# is part of `all` and of the Debian package (component vsing), not of target vsing: README's first build
# (`cmake --build --preset release`) does not run it. Without help2man (Debian package help2man) there are
# no pages, and configure says so.
find_program(VSING_HELP2MAN help2man)
find_program(VSING_GZIP gzip)
set(VSING_MAN_DIR ${PROJECT_BINARY_DIR}/man/man1)
if(VSING_HELP2MAN AND VSING_GZIP AND TARGET vsing)
  set(_vsing_man_stamp ${PROJECT_BINARY_DIR}/man/man1.stamp)
  add_custom_command(OUTPUT ${_vsing_man_stamp}
    COMMAND ${CMAKE_COMMAND} -DVSING=$<TARGET_FILE:vsing> -DOUT=${VSING_MAN_DIR} -DVERSION=${PROJECT_VERSION}
            -DHELP2MAN=${VSING_HELP2MAN} -DGZIP=${VSING_GZIP} -DSTAMP=${_vsing_man_stamp}
            -P ${CMAKE_CURRENT_LIST_DIR}/vsing_man_pages.cmake
    DEPENDS vsing ${CMAKE_CURRENT_LIST_DIR}/vsing_man_pages.cmake
    COMMENT "Manual pages of vsing and its commands (help2man)" VERBATIM)
  add_custom_target(vsing_man ALL DEPENDS ${_vsing_man_stamp})
  # The directory as the last build left it; an install before any build of vsing_man installs nothing.
  install(DIRECTORY ${VSING_MAN_DIR}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT vsing OPTIONAL
    FILES_MATCHING PATTERN "*.1.gz")
  set(VSING_HAVE_MAN_PAGES ON)
else()
  message(STATUS "help2man or gzip not found: no manual pages (Debian package help2man)")
  set(VSING_HAVE_MAN_PAGES OFF)
endif()
