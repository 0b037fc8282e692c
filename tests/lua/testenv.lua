--[[ testenv.lua: where the project's own specs find things. ctest sets
TENTACLE_SRC (the source tree) and TENTACLE_TMP (a scratch directory in
the build tree, kept after the run to look at); TENTACLE_HOST, the host
program, is read by tentacle.spec. ]]
local M = {}

M.src = os.getenv("TENTACLE_SRC") or "."
M.tmp = os.getenv("TENTACLE_TMP") or "/tmp/tentacle-lua-tests"
os.execute("mkdir -p '" .. M.tmp .. "'")

return M
