function lines = sph_text_lines (file)
% SPH_TEXT_LINES  The lines of a text file as a cell array (no line ends).
%
%   lines = sph_text_lines(FILE)
%
% A final line end does not make an extra empty line; CR LF is accepted.
% Used by the sph_read_* readers of matlab-compat.
%
% Part of sphysics-rs matlab-compat. GPL-3.0-or-later.

  fid = fopen (file, 'r');
  if (fid < 0)
    error ('%s: cannot open the file', file);
  end
  text = fread (fid, Inf, '*char')';
  fclose (fid);
  text = strrep (text, sprintf ('\r\n'), sprintf ('\n'));
  if (isempty (text))
    lines = {};
    return;
  end
  if (text(end) == sprintf ('\n'))
    text = text(1:end-1);
  end
  lines = strsplit (text, sprintf ('\n'));
end
