# app/version/version.cmake: writes OUT (rs_version_commit.h), the commit the build is
# made from, at every build; the file is touched only when the commit changes, so nothing
# rebuilds for nothing. Run as: cmake -DSOURCE=... -DOUT=... -P version.cmake
execute_process(COMMAND git -C "${SOURCE}" rev-parse --short=12 HEAD OUTPUT_VARIABLE commit
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR commit STREQUAL "")
  set(commit "unknown")  # (a source tarball: no git)
else()
  execute_process(COMMAND git -C "${SOURCE}" status --porcelain --untracked-files=no OUTPUT_VARIABLE changes
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT changes STREQUAL "")
    set(commit "${commit}, with changes")
  endif()
endif()
file(WRITE "${OUT}.new" "#define RS_COMMIT \"${commit}\"\n")
file(COPY_FILE "${OUT}.new" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.new")
