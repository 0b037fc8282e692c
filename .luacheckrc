-- luacheck configuration of tentacle (ctest `luacheck`: every warning
-- fails). Protocols, modules and scripts are Lua 5.4 run by the host
-- program `tentacle` or stock lua5.4; the host adds no global of its own
-- beyond `arg` (which lua5.4 has too). Specs run under busted.
std = "lua54"
max_line_length = 120
-- `not (x >= lo)` is how this code makes NaN fail a range check
ignore = {"581"}
-- methods keep the colon form for a uniform API even when self is unused
self = false

files["tests/lua"] = {std = "+busted"}
files["tests/examples"] = {std = "+busted"}
files["**/*_spec.lua"] = {std = "+busted"}
exclude_files = {"tests/lua/fixtures/undefined_global.lua"}
