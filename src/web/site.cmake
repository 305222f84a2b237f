# cmake -DSRC=<source dir> -DOUT=<site dir> -P site.cmake: copies web/ and the
# shipped scenarios into the site, and writes scenarios/index.json, the list
# the page offers (file names, relative to the site).
file(GLOB_RECURSE page RELATIVE ${SRC}/web ${SRC}/web/*)
foreach(f IN LISTS page)
  configure_file(${SRC}/web/${f} ${OUT}/${f} COPYONLY)
endforeach()
file(GLOB shipped RELATIVE ${SRC}/scenarios ${SRC}/scenarios/*.toml ${SRC}/scenarios/examples/*.toml)
list(SORT shipped)
set(entries "")
foreach(f IN LISTS shipped)
  configure_file(${SRC}/scenarios/${f} ${OUT}/scenarios/${f} COPYONLY)
  if(entries)
    string(APPEND entries ",\n")
  endif()
  string(APPEND entries "  \"${f}\"")
endforeach()
file(WRITE ${OUT}/scenarios/index.json "[\n${entries}\n]\n")
