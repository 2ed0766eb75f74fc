-- reefc lsp under a real editor: Neovim's own LSP client (vim.lsp, Neovim 0.7) attached to
-- `reefc lsp` on a spec's buffer. Run as
--   REEFC=build/reefc REEF_LSP_DIR=/tmp/dir nvim --headless -u NONE -c 'luafile tests/e2e/lsp_neovim.lua'
-- It checks the diagnostics' ranges against Neovim's own UTF-16 conversion of the line,
-- hover text, completion items and go-to-definition, then an edit that fixes the spec
-- clearing the diagnostics; it quits 0 when all hold, 1 (with the failures on stderr) when not.
local reefc = os.getenv('REEFC')
local dir = os.getenv('REEF_LSP_DIR')
local failures = {}
local published = {}

local function check(ok, what)
  if not ok then
    table.insert(failures, what)
  end
end

local function wait_for(what, timeout, cond)
  local ok = vim.wait(timeout, cond, 10)
  check(ok, 'timed out waiting for ' .. what)
  return ok
end

local function find(diagnostics, prefix)
  for _, d in ipairs(diagnostics) do
    if d.message:sub(1, #prefix) == prefix then
      return d
    end
  end
  return nil
end

local function request(buf, method, params)
  local results = vim.lsp.buf_request_sync(buf, method, params, 10000)
  if not results then
    check(false, method .. ' got no answer')
    return nil
  end
  for _, r in pairs(results) do
    check(r.err == nil, method .. ' failed: ' .. vim.inspect(r.err))
    return r.result
  end
  return nil
end

local function main()
  assert(reefc and dir, 'REEFC and REEF_LSP_DIR name reefc and a scratch folder')
  vim.fn.mkdir(dir, 'p')
  local path = dir .. '/spec.yaml'
  local lines = {
    'version: 1',
    'scene:',
    '  - {kind: point, radius: 1, "crème🦀": 1, centr: 2}',
    '  - kind: point',
    '    name: ball',
    '    radius: 1',
    'contact:',
    '  - between: [ball, balk]',
  }
  vim.fn.writefile(lines, path)
  local id = vim.lsp.start_client({
    cmd = { reefc, 'lsp' },
    name = 'reef',
    root_dir = dir,
    flags = { debounce_text_changes = 20 },
    handlers = {
      ['textDocument/publishDiagnostics'] = function(_, result)
        table.insert(published, result)
      end,
    },
  })
  assert(id, 'vim.lsp.start_client started no client')
  vim.cmd('edit ' .. path)
  local buf = vim.api.nvim_get_current_buf()
  local uri = vim.uri_from_bufnr(buf)
  vim.lsp.buf_attach_client(buf, id)
  if not wait_for('the diagnostics of the opened spec', 20000, function() return #published > 0 end) then
    return
  end
  -- The schema's errors first: lowering (and its check of the contact's names) waits for them.
  local first = published[#published].diagnostics
  check(#first == 2, 'expected 2 diagnostics on open, found ' .. vim.inspect(first))

  -- Ranges in UTF-16 units, as Neovim itself converts the line's bytes.
  local function utf16(line, bytes)
    local _, u = vim.str_utfindex(line, bytes)
    return u
  end
  local l2 = lines[3]
  local centr = find(first, '/scene/0/centr: unknown key')
  check(centr ~= nil, 'no unknown-key diagnostic for centr: ' .. vim.inspect(first))
  if centr then
    local at = utf16(l2, l2:find('centr', 1, true) - 1)
    check(centr.code == 'unknown-key', 'centr: code ' .. tostring(centr.code))
    check(centr.range.start.line == 2 and centr.range.start.character == at and centr.range['end'].character == at + 5,
      'centr: range ' .. vim.inspect(centr.range) .. ', expected line 2 from ' .. at)
    check(at ~= l2:find('centr', 1, true) - 1, 'the line has bytes beyond ASCII before centr')
  end
  local quoted = find(first, '/scene/0/cr')
  if quoted then
    local from = utf16(l2, l2:find('"cr', 1, true) - 1)
    local to = utf16(l2, l2:find('": 1, centr', 1, true))
    check(quoted.range.start.character == from and quoted.range['end'].character == to,
      'the quoted key: range ' .. vim.inspect(quoted.range) .. ', expected ' .. from .. ' to ' .. to)
  else
    check(false, 'no diagnostic for the quoted key')
  end

  -- Hover on a key: the schema's words for it.
  local hover = request(buf, 'textDocument/hover', { textDocument = { uri = uri }, position = { line = 5, character = 6 } })
  local text = hover and hover.contents and hover.contents.value or ''
  check(text:find('Surface radius', 1, true) ~= nil, 'hover on radius: ' .. vim.inspect(hover))

  -- Go to definition: the name in the contact, to the item's name.
  local def = request(buf, 'textDocument/definition', { textDocument = { uri = uri }, position = { line = 7, character = 16 } })
  check(def and def.uri == uri and def.range.start.line == 4 and def.range.start.character == 10,
    'definition of ball: ' .. vim.inspect(def))

  -- An edit as typed: a new line in the second item, then completion of its keys there.
  vim.api.nvim_buf_set_lines(buf, 6, 6, false, { '    ker' })
  local completion = request(buf, 'textDocument/completion', { textDocument = { uri = uri }, position = { line = 6, character = 7 } })
  local labels = {}
  for _, item in ipairs(completion and completion.items or {}) do
    labels[item.label] = true
  end
  check(labels.kernel and labels.centre and not labels.radius and not labels.name,
    'completion after "    ker": ' .. vim.inspect(vim.tbl_keys(labels)))

  -- The keys fixed (the typed line gone, then the item rewritten as one types it): the
  -- semantic error shows, the contact naming no scene item, at the whole name.
  vim.api.nvim_buf_set_lines(buf, 6, 7, false, {})
  vim.api.nvim_buf_set_lines(buf, 2, 3, false, { '  - {kind: point, radius: 1, centre: [0, 0, 0], name: crème}' })
  vim.api.nvim_buf_set_lines(buf, 2, 3, false, { '  - {kind: point, radius: 1, centre: [0, 0, 0], name: bowl}' })
  local balk
  wait_for('the semantic diagnostic', 20000, function()
    local last = published[#published]
    balk = last and #last.diagnostics == 1 and find(last.diagnostics, "/contact/0/between/1: no scene item is named 'balk'")
    return balk
  end)
  check(balk and balk.code == 'unknown-name' and balk.range.start.line == 7 and balk.range.start.character == 20
    and balk.range['end'].character == 24, 'unknown-name for balk: ' .. vim.inspect(published[#published]))
  -- The name fixed: the diagnostics clear.
  vim.api.nvim_buf_set_lines(buf, 7, 8, false, { '  - between: [ball, bowl]' })
  wait_for('the diagnostics to clear', 20000, function()
    local last = published[#published]
    return last and #last.diagnostics == 0
  end)
  local server = vim.lsp.get_client_by_id(id)
  server.stop()
  wait_for('the server to stop', 5000, function() return server.is_stopped() end)
end

local ok, err = pcall(main)
if not ok then
  table.insert(failures, 'error: ' .. tostring(err))
end
if #failures > 0 then
  io.stderr:write('reefc lsp under Neovim: ' .. #failures .. ' failure(s)\n  ' .. table.concat(failures, '\n  ') .. '\n')
  vim.cmd('cquit 1')
else
  io.stdout:write('reefc lsp under Neovim: diagnostics, ranges, hover, definition, completion and the fix all hold\n')
  vim.cmd('qall!')
end
