function F = sph_test_fields (file, width, nfields)
% SPH_TEST_FIELDS  Numbers of a fixed-width text file, field by field (tests).
%
%   F = sph_test_fields(FILE, WIDTH, NFIELDS)
%
% Cuts every line of FILE into NFIELDS fields of WIDTH characters and
% converts each with str2double, independently of load/textread/sscanf,
% so that the tests can compare what those calls return with the text.
% Fails when a line is not NFIELDS*WIDTH characters long or a field is not
% a number. A field with a 3-digit exponent and no E (0.12345678-100) is
% read as Fortran means it.
%
% Part of sphysics-rs matlab-compat tests. GPL-3.0-or-later.

  lines = sph_text_lines (file);
  len = cellfun (@numel, lines);
  bad = find (len ~= width * nfields, 1);
  if (~isempty (bad))
    error ('%s:%d: expected %d characters (%d fields of %d), found %d', ...
           file, bad, width * nfields, nfields, width, len(bad));
  end
  L = char (lines);                              % n x (width*nfields)
  cells = cellstr (reshape (L', width, [])');    % one row per field
  % Fortran drops the E of a 3-digit exponent: 0.12345678-100
  cells = regexprep (cells, '^(\s*[-+]?[0-9.]+)([-+][0-9]{3})$', '$1E$2');
  G = reshape (str2double (cells), nfields, []);
  bad = find (isnan (G), 1);
  if (~isempty (bad))
    error ('%s:%d: field %d is not a number: "%s"', file, ceil (bad / nfields), ...
           mod (bad - 1, nfields) + 1, cells{bad});
  end
  F = G';
end
