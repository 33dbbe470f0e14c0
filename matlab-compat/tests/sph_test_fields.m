function F = sph_test_fields (file, width, nfields)
% SPH_TEST_FIELDS  Numbers of a fixed-width text file, field by field (tests).
%
%   F = sph_test_fields(FILE, WIDTH, NFIELDS)
%
% Cuts every line of FILE into NFIELDS fields of WIDTH characters and
% converts each with str2double, independently of load/textread/sscanf,
% so that the tests can compare what those calls return with the text.
% Fails when a line is not NFIELDS*WIDTH characters long or a field is not
% a number.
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
  F = reshape (str2double (cells), nfields, [])';
  bad = find (isnan (F), 1);
  if (~isempty (bad))
    error ('%s: field %d is not a number', file, bad);
  end
end
