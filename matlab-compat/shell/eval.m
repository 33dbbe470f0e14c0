function varargout = eval (try_code, catch_code)
% EVAL  Octave's eval, also running MATLAB's '!command' shell escapes.
%
%   eval('!copy PART_0001 PART')   copies the file (as on Windows)
%   eval('!ls')                    runs the command in the shell
%   eval(CODE), eval(TRY, CATCH), [a, b] = eval(CODE)
%                                  unchanged: evaluated in the caller
%
% OPT-IN, in its own folder (addpath matlab-compat/shell): it SHADOWS
% Octave's built-in eval for the whole session. Octave's parser has no '!'
% shell escape ("parse error: syntax error >>> !copy ..."), and no shim can
% change the parser; SPHYSICS2D_Plot_Magnitude.m reaches the shell only
% through eval of a '!copy <file> PART' string, so wrapping eval is enough.
% A string whose first non-blank character is '!' runs in the shell, with
% the DOS commands copy, del/erase and move/ren done by copyfile, delete
% and movefile where there is no DOS; any other string goes to Octave's
% evalin('caller', ...), i.e. it behaves as the built-in eval.
%
% Part of sphysics-rs matlab-compat. GPL-3.0-or-later.

  if (ischar (try_code))
    code = strtrim (try_code);
    if (~isempty (code) && code(1) == '!')
      sph_shell_escape (strtrim (code(2:end)));
      return;
    end
  end
  if (nargin < 2)
    if (nargout > 0)
      [varargout{1:nargout}] = evalin ('caller', try_code);
    else
      evalin ('caller', try_code);
    end
  else
    if (nargout > 0)
      [varargout{1:nargout}] = evalin ('caller', try_code, catch_code);
    else
      evalin ('caller', try_code, catch_code);
    end
  end
end

function sph_shell_escape (cmd)
  words = regexp (cmd, '"[^"]*"|\S+', 'match');
  words = strrep (words, '"', '');
  if (isempty (words))
    return;
  end
  if (ispc ())
    system (cmd);
    return;
  end
  switch (lower (words{1}))
    case 'copy'
      need (words, 3, cmd);
      copyfile (words{2}, words{3});
    case {'del', 'erase'}
      need (words, 2, cmd);
      delete (words{2:end});
    case {'move', 'ren', 'rename'}
      need (words, 3, cmd);
      movefile (words{2}, words{3});
    otherwise
      system (cmd);
  end
end

function need (words, n, cmd)
  if (numel (words) < n)
    error ('eval: cannot run "!%s": expected %d words, found %d', cmd, n, numel (words));
  end
end
