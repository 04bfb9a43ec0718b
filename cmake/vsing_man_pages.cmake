# SPDX-License-Identifier: GPL-3.0-or-later
# Writes the manual pages of a built vsing (cmake -P, run by the vsing_man target of VsingManPages.cmake):
# vsing.1.gz and vsing-<command>.1.gz for every command that the program's own `vsing --help` lists, each
# page help2man's rendering of `vsing [<command>] --help`. Nothing here repeats an option or a command name.
#   -DVSING=<the built binary> -DOUT=<directory of the pages> -DVERSION=<x.y.z> -DHELP2MAN=... -DGZIP=...
#   -DSTAMP=<file touched on success>
foreach(v VSING OUT VERSION HELP2MAN GZIP STAMP)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "vsing_man_pages.cmake: -D${v}=... is required")
  endif()
endforeach()

# The pages are assembled in a scratch directory and moved into place at the end: a failed run leaves the
# previous pages, never a partial set. The program runs as `vsing` from PATH (bin/vsing, a link to the
# binary), so that its usage lines read "vsing servo [OPTIONS] ..." and not the build directory's path; the
# wrappers help2man runs are in wrap/, which is not on PATH (wrap/vsing calls bin/vsing, not itself), and
# nothing is ever written into bin/ after the link (it would write through it into the binary).
set(work ${OUT}.tmp)
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work}/bin ${work}/wrap ${work}/man1)
file(CREATE_LINK ${VSING} ${work}/bin/vsing SYMBOLIC)
set(ENV{PATH} "${work}/bin:$ENV{PATH}")
if(IS_SYMLINK ${work}/wrap/vsing OR NOT IS_SYMLINK ${work}/bin/vsing)
  message(FATAL_ERROR "vsing_man_pages.cmake: ${work}/bin/vsing is not the link to ${VSING}")
endif()
# help2man dates the page from SOURCE_DATE_EPOCH: the day of the package's changelog (VsingPackage.cmake),
# so that the pages' bytes do not depend on the build day.
set(ENV{SOURCE_DATE_EPOCH} 1797638400)  # 2026-12-19 00:00:00 UTC
set(ENV{LC_ALL} C.UTF-8)

execute_process(COMMAND vsing --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "vsing --help exited with ${rc}")
endif()
# The command list: the lines "  <name>   <one line on what it does>" after "Subcommands:".
string(REPLACE ";" "\\;" help "${help}")
string(REPLACE "\n" ";" lines "${help}")
set(in_list FALSE)
set(commands)
foreach(line IN LISTS lines)
  if(line MATCHES "^Subcommands:")
    set(in_list TRUE)
  elseif(in_list AND line MATCHES "^  ([a-z][a-z0-9-]*)  +(.+)$")
    list(APPEND commands ${CMAKE_MATCH_1})
    set(what_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
  elseif(in_list AND NOT line STREQUAL "")
    set(in_list FALSE)
  endif()
endforeach()
list(LENGTH commands n)
if(n EQUAL 0)
  message(FATAL_ERROR "vsing --help lists no subcommands (expected lines after 'Subcommands:')")
endif()

# CLI11 writes "-o,--output"; help2man sets an option in bold up to the first comma only, so the filter in
# front of it adds the space GNU's help style has ("-o, --output").
function(vsing_man_page page prog name see_also)
  set(wrapper ${work}/wrap/${page})
  file(WRITE ${wrapper} "#!/bin/sh\nvsing ${prog} \"$@\" | sed -e 's/^\\(  *-[A-Za-z0-9]\\),--/\\1, --/'\n")
  file(CHMOD ${wrapper} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  file(WRITE ${work}/${page}.h2m "[SEE ALSO]\n${see_also}\n")
  execute_process(COMMAND ${HELP2MAN} --no-info --section=1 --version-string=${VERSION} "--name=${name}"
                          --include=${work}/${page}.h2m --output=${work}/man1/${page}.1 ${wrapper}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${work}/man1/${page}.1)
    message(FATAL_ERROR "help2man ${page} failed (${rc}): ${err}")
  endif()
  execute_process(COMMAND ${GZIP} -9nf ${work}/man1/${page}.1 RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip -9n ${page}.1 failed (${rc})")
  endif()
endfunction()

set(see)
foreach(c IN LISTS commands)
  string(APPEND see ".BR vsing-${c} (1)\n")
endforeach()
vsing_man_page(vsing "" "singularities of three-point visual servoing: maps, cylinder, active vision"
  "${see}The command's documentation: /usr/share/doc/vsing (docs/commands.md in the source tree).")
foreach(c IN LISTS commands)
  vsing_man_page(vsing-${c} ${c} "${what_${c}}" ".BR vsing (1)")
endforeach()

file(REMOVE_RECURSE ${OUT})
file(RENAME ${work}/man1 ${OUT})
file(REMOVE_RECURSE ${work})
file(TOUCH ${STAMP})
