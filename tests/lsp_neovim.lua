-- A real client for `ecgc lsp`: headless Neovim (0.7 or later) opens a grammar file of the
-- robot grammar with the server attached, makes a defect and waits for its diagnostic,
-- mends it and waits for the diagnostics to clear, then jumps to a definition.
-- tests/test_lsp_neovim.cpp runs it:
--   ECGC=build/bin/ecgc GRM=file.grm RESULT=out.txt nvim --headless --clean -c 'luafile THIS'
-- and reads RESULT: one `key=value` line per finding.
local ecgc, grm, result_path = os.getenv('ECGC'), os.getenv('GRM'), os.getenv('RESULT')
local lines = {}
local function note(key, value) table.insert(lines, key .. '=' .. tostring(value)) end
local function finish()
  local f = io.open(result_path, 'w')
  f:write(table.concat(lines, '\n') .. '\n')
  f:close()
  vim.cmd('qa!')
end
local function find_line(pattern)
  for i, l in ipairs(vim.api.nvim_buf_get_lines(0, 0, -1, false)) do
    if l:find(pattern, 1, true) then return i, l end
  end
end
local function codes()
  local out = {}
  for _, d in ipairs(vim.diagnostic.get(0)) do
    table.insert(out, tostring(d.code or (d.user_data and d.user_data.lsp and d.user_data.lsp.code)))
  end
  return out
end
local function has_code(code)
  for _, c in ipairs(codes()) do if c == code then return true end end
  return false
end

local ok, err = pcall(function()
  vim.cmd('edit ' .. vim.fn.fnameescape(grm))
  local id = vim.lsp.start_client({
    name = 'ecgc',
    cmd = { ecgc, 'lsp' },
    root_dir = vim.fn.fnamemodify(grm, ':h'),
  })
  note('client', id ~= nil)
  vim.lsp.buf_attach_client(0, id)
  note('initialized', vim.wait(20000, function()
    local c = vim.lsp.get_client_by_id(id)
    return c ~= nil and c.initialized
  end, 50))

  -- A misspelt parent: the server reports undefined-type.
  local n, text = find_line('subcase of Kernel, GeneralTypeCxn')
  note('found_line', n ~= nil)
  local broken = text:gsub('Kernel,', 'Kernal,')
  vim.api.nvim_buf_set_lines(0, n - 1, n, false, { broken })
  note('defect_reported', vim.wait(20000, function() return has_code('undefined-type') end, 50))
  for _, d in ipairs(vim.diagnostic.get(0)) do
    local code = d.code or (d.user_data and d.user_data.lsp and d.user_data.lsp.code)
    if code == 'undefined-type' then note('defect_line', d.lnum + 1) end
  end
  vim.api.nvim_buf_set_lines(0, n - 1, n, false, { text })
  note('defect_cleared', vim.wait(20000, function() return #vim.diagnostic.get(0) == 0 end, 50))

  -- Go to definition: `Referent` in `meaning: Referent` is a schema of general-meaning.grm.
  local m, meaning = find_line('meaning: Referent')
  vim.api.nvim_win_set_cursor(0, { m, meaning:find('Referent', 1, true) + 1 })
  vim.lsp.buf.definition()
  note('jumped', vim.wait(20000, function()
    return vim.api.nvim_buf_get_name(0):find('general-meaning.grm', 1, true) ~= nil
  end, 50))
  note('definition_file', vim.fn.fnamemodify(vim.api.nvim_buf_get_name(0), ':t'))
  local cursor = vim.api.nvim_win_get_cursor(0)
  note('definition_line', vim.api.nvim_buf_get_lines(0, cursor[1] - 1, cursor[1], false)[1])
end)
note('ok', ok)
if not ok then note('error', err) end
finish()
