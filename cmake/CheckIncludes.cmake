# The include rules' scan: fails when one of SOURCES includes a header whose #include line
# contains one of FORBIDDEN, with RULE as the first line of the message.
# Called by the rule files (CheckPlannerIncludes.cmake, CheckCommonIncludes.cmake), which set
# FORBIDDEN and RULE; SOURCES and (optionally) STAMP come from their -D arguments.
set(failures "")
foreach(src IN LISTS SOURCES)
  file(STRINGS "${src}" lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS lines)
    foreach(bad IN LISTS FORBIDDEN)
      string(FIND "${line}" "${bad}" at)
      if(NOT at EQUAL -1)
        string(APPEND failures "\n  ${src}: ${line}")
      endif()
    endforeach()
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "${RULE}:${failures}")
endif()
if(STAMP)
  file(WRITE "${STAMP}" "ok\n")
endif()
