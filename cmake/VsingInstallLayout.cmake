# Where an installed vsing keeps its shared files, and how an installed program finds them: the scenarios
# and point files in <datadir>/vsing/data, the analysis scripts in <datadir>/vsing/analysis. The programs
# look them up relative to their own directory (vsing::installed_dir), so /usr/bin/vsing finds
# /usr/share/vsing and a copy unpacked under any root (dpkg-deb -x) finds its own.
set(VSING_INSTALL_SHAREDIR ${CMAKE_INSTALL_DATADIR}/vsing)
function(vsing_relative_install_path out from to)
  foreach(v from to)
    if(NOT IS_ABSOLUTE "${${v}}")
      set(${v} "/prefix/${${v}}")
    endif()
  endforeach()
  file(RELATIVE_PATH rel "${from}" "${to}")
  set(${out} "${rel}" PARENT_SCOPE)
endfunction()
vsing_relative_install_path(VSING_INSTALL_DATA_REL ${CMAKE_INSTALL_BINDIR} ${VSING_INSTALL_SHAREDIR}/data)
vsing_relative_install_path(VSING_INSTALL_ANALYSIS_REL ${CMAKE_INSTALL_BINDIR} ${VSING_INSTALL_SHAREDIR}/analysis)
