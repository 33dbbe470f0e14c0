function [dt, header] = sph_read_dt (file)
% SPH_READ_DT  Read the solver's DT file (time-step history at each output).
%
%   [dt, header] = sph_read_dt(FILE)
%
% FILE is the DT file or the folder holding it (default: the current
% folder). DT starts with one header line (" time dt1 dt2 dt_new"), then
% one line per output (every PART_nnnn, DETPART_nnnn and the final EPART)
% with 4 numbers. dt is a struct with the columns as fields time, dt1, dt2,
% dt_new (column vectors) and all, the N-by-4 matrix; header is the header
% line as written. The original routines read the same data with textread
% (four %f columns, one header line) and take the number of records minus
% one as the number of PART files (the last record is EPART's).
%
% Errors name the file, the line, what was expected and what was found.
%
% Part of sphysics-rs matlab-compat. GPL-3.0-or-later.

  if (nargin < 1 || isempty (file))
    file = '.';
  end
  if (exist (file, 'dir'))
    file = fullfile (file, 'DT');
  end
  lines = sph_text_lines (file);
  if (isempty (lines))
    error ('%s:1: expected the header line " time dt1 dt2 dt_new", found an empty file', file);
  end
  header = lines{1};
  [~, count] = sscanf (header, '%f');
  if (count > 0 || isempty (strtrim (header)))
    error ('%s:1: expected the header line " time dt1 dt2 dt_new", found "%s"', file, header);
  end
  n = numel (lines) - 1;
  all_ = zeros (n, 4);
  for k = 1:n
    [v, count] = sscanf (sph_fix_exponents (lines{k+1}), '%f');
    if (count ~= 4)
      error ('%s:%d: expected 4 numbers (time dt1 dt2 dt_new), found "%s"', file, k + 1, lines{k+1});
    end
    all_(k, :) = v';
  end
  dt = struct ('time', all_(:, 1), 'dt1', all_(:, 2), 'dt2', all_(:, 3), ...
               'dt_new', all_(:, 4), 'all', all_);
end
