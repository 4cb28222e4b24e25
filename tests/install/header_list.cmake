# cmake -DPREFIX=DIR -DDOC=docs/library.md -P header_list.cmake
# Fails unless the headers installed under PREFIX/include are exactly those
# the table of docs/library.md names (its `mrdfs/LIBRARY/NAME.hpp` entries):
# a public header missing from the docs, or an internal one installed, fails.
file(GLOB_RECURSE installed RELATIVE ${PREFIX}/include ${PREFIX}/include/mrdfs/*.hpp)
file(READ ${DOC} text)
string(REGEX MATCHALL "`mrdfs/[a-z_]+/[a-z0-9_]+\\.hpp`" named "${text}")
set(listed)
foreach(entry IN LISTS named)
  string(REPLACE "`" "" entry ${entry})
  list(APPEND listed ${entry})
endforeach()
list(REMOVE_DUPLICATES listed)
list(SORT installed)
list(SORT listed)
set(missing ${installed})
list(REMOVE_ITEM missing ${listed})
set(extra ${listed})
list(REMOVE_ITEM extra ${installed})
if(missing OR extra)
  message(FATAL_ERROR "installed but not in ${DOC}: ${missing}\nin ${DOC} but not installed: ${extra}")
endif()
list(LENGTH installed count)
message(STATUS "${count} installed headers, each listed in ${DOC}")
