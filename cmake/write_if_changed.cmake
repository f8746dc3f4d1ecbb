# write_if_changed(path text): writes `text` to `path` only when it differs from what is there,
# so a generated source that did not change keeps its timestamp and nothing rebuilds. For the
# generator scripts run with cmake -P (common/version, worker/sim/models).
function(write_if_changed path text)
  set(old "")
  if(EXISTS ${path})
    file(READ ${path} old)
  endif()
  if(NOT old STREQUAL text)
    file(WRITE ${path} "${text}")
  endif()
endfunction()
