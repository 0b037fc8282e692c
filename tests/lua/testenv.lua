--[[ testenv.lua: where the project's own specs find things. ctest sets
TENTACLE_SRC (the source tree) and TENTACLE_TMP (a scratch directory in
the build tree, kept after the run to look at); TENTACLE_HOST, the host
program, is read by tentacle.spec. ]]
local M = {}

M.src = os.getenv("TENTACLE_SRC") or "."
M.tmp = os.getenv("TENTACLE_TMP") or "/tmp/tentacle-lua-tests"
os.execute("mkdir -p '" .. M.tmp .. "'")

-- the state sections of checkpoint path (everything but the host's
-- blob), to compare two runs' states byte for byte
function M.checkpoint_state(path)
  local f = assert(io.open(path, "rb"))
  local d = f:read("a")
  f:close()
  assert(#d > 40, path .. ": not a checkpoint")
  local nsect = string.unpack("=I4", d, 17)
  local p, parts = 41, {}
  for _ = 1, nsect do
    local tag, es, n = string.unpack("=c4I4I8", d, p)
    local bytes = es * n
    if tag ~= "XTRA" then parts[#parts + 1] = d:sub(p, p + 15 + bytes) end
    p = p + 16 + bytes + (8 - bytes % 8) % 8
  end
  return table.concat(parts)
end

return M
