function varargout = sph_read_matlabin (file)
% SPH_READ_MATLABIN  Read the generator's matlabin file.
%
%   m = sph_read_matlabin(FILE)
%   [np, vlx, vly, vlz, out, nb, nbf] = sph_read_matlabin(FILE)
%
% FILE is the matlabin file or the folder holding it (default: the current
% folder). matlabin holds 7 numbers, one a line (list-directed): np (number
% of particles), vlx, vly, vlz (box size; vly is 0 in 2-D), out (output
% interval, s), nb (boundary particles), nbf (fixed boundary particles;
% nbf < nb when there are moving boundaries). With one output the result is
% a struct with these fields; the integers are doubles holding whole values.
%
% Errors name the file, the line, what was expected and what was found.
%
% Part of sphysics-rs matlab-compat. GPL-3.0-or-later.

  if (nargin < 1 || isempty (file))
    file = '.';
  end
  if (exist (file, 'dir'))
    file = fullfile (file, 'matlabin');
  end
  names = {'np', 'vlx', 'vly', 'vlz', 'out', 'nb', 'nbf'};
  lines = sph_text_lines (file);
  lines = lines(~cellfun (@(s) all (isspace (s)), lines));
  if (numel (lines) ~= numel (names))
    error ('%s: expected %d lines (np, vlx, vly, vlz, out, nb, nbf), found %d', ...
           file, numel (names), numel (lines));
  end
  m = struct ();
  for k = 1:numel (names)
    [v, count, msg] = sscanf (lines{k}, '%f');
    if (count ~= 1)
      error ('%s:%d: expected one number (%s), found "%s"', file, k, names{k}, lines{k});
    end
    m.(names{k}) = v;
  end
  for k = [1 6 7]
    if (m.(names{k}) ~= fix (m.(names{k})) || m.(names{k}) < 0)
      error ('%s:%d: expected a non-negative integer (%s), found "%s"', ...
             file, k, names{k}, strtrim (lines{k}));
    end
  end
  if (m.nb > m.np || m.nbf > m.nb)
    error ('%s: expected nbf <= nb <= np, found np=%d nb=%d nbf=%d', file, m.np, m.nb, m.nbf);
  end
  if (nargout <= 1)
    varargout{1} = m;
  else
    for k = 1:nargout
      varargout{k} = m.(names{k});
    end
  end
end
