% TEST_SHELL  The opt-in eval of matlab-compat/shell: '!' shell escapes.
%
% Run in a case folder with matlab-compat and matlab-compat/tests on the
% path; adds matlab-compat/shell itself. Checks
% an eval of a '!copy <file> PART' string (SPHYSICS2D_Plot_Magnitude.m),
% and that ordinary eval calls (statements, outputs, try/catch strings,
% variables of the caller) behave as Octave's built-in eval.
%
% Part of sphysics-rs matlab-compat tests. GPL-3.0-or-later.

addpath (fullfile (fileparts (which ('moviein')), 'shell'));
assert (~isempty (strfind (which ('eval'), 'shell')), 'eval is not the matlab-compat/shell one: %s', which ('eval'));

src = sprintf ('PART_%04d', 1);
if (exist ('PART', 'file'))
  delete ('PART');
end
eval (sprintf ('!copy %s PART', src));
a = fileread ('PART');
b = fileread (src);
assert (strcmp (a, b), '!copy did not copy %s to PART', src);
eval ('!del PART');
assert (~exist ('PART', 'file'), '!del did not delete PART');
eval ('!echo shell-escape-works > shell_echo.txt');
assert (~isempty (strfind (fileread ('shell_echo.txt'), 'shell-escape-works')));
delete ('shell_echo.txt');

% ordinary eval, in the caller's workspace
eval ('x_from_eval = 6 * 7;');
assert (x_from_eval == 42);
fn = '';
eval (sprintf ('fn = ''PART_%04d'';', 1));
assert (strcmp (fn, 'PART_0001'));
fid = eval (sprintf ('fopen (''%s'', ''w'')', 'shell_eval_out.txt'));
assert (fid > 2);
fclose (fid);
delete ('shell_eval_out.txt');
[p, q] = eval ('deal (1, 2)');
assert (p == 1 && q == 2);
eval ('error (''boom'')', 'caught = lasterr ();');
assert (~isempty (strfind (caught, 'boom')));
function_result = cellfun (@(s) eval (s), {'1+1', '2*3'});
assert (isequal (function_result, [2 6]));
rmpath (fullfile (fileparts (which ('moviein')), 'shell'));
assert (exist ('eval') == 5, 'eval is still shadowed after rmpath');
disp ('PASS test_shell');
