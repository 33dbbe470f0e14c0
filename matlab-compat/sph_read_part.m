function [P, cols] = sph_read_part (file, np)
% SPH_READ_PART  Read a particle file: IPART, PART_nnnn, DETPART_nnnn, EPART.
%
%   P = sph_read_part(FILE)
%   [P, cols] = sph_read_part(FILE, NP)
%
% Each line holds one particle as 7 fields of Fortran 7E16.8 (112
% characters): x, z, u, w, rho (density), p (pressure), mass. Boundary
% particles come first (1..nb, fixed ones 1..nbf), then the fluid
% (nb+1..np). P is the np-by-7 matrix, equal to what load(FILE) gives;
% cols is a struct with the columns as fields x, z, u, w, rho, p, mass.
% FILE may also be a frame number: 0 for IPART, k for PART_k (4 digits), in
% the current folder. With NP (e.g. from sph_read_matlabin), the number of
% lines is checked too.
%
% Errors name the file, the line, what was expected and what was found.
%
% Part of sphysics-rs matlab-compat. GPL-3.0-or-later.

  if (isnumeric (file))
    if (file == 0)
      file = 'IPART';
    else
      file = sprintf ('PART_%04d', file);
    end
  end
  lines = sph_text_lines (file);
  n = numel (lines);
  if (nargin >= 2 && n ~= np)
    error ('%s: expected %d lines (np particles), found %d', file, np, n);
  end
  P = zeros (n, 7);
  for k = 1:n
    [v, count] = sscanf (sph_fix_exponents (lines{k}), '%f');
    if (count ~= 7)
      error ('%s:%d: expected 7 numbers (x z u w rho p mass), found %d in "%s"', ...
             file, k, count, lines{k});
    end
    P(k, :) = v';
  end
  if (nargout > 1)
    cols = struct ('x', P(:, 1), 'z', P(:, 2), 'u', P(:, 3), 'w', P(:, 4), ...
                   'rho', P(:, 5), 'p', P(:, 6), 'mass', P(:, 7));
  end
end
