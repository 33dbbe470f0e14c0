function s = sph_fix_exponents (s)
% SPH_FIX_EXPONENTS  Make Fortran E fields with 3-digit exponents readable.
%
%   s = sph_fix_exponents(s)
%
% Fortran's Ew.d edit descriptor drops the letter E when the exponent has
% three digits (1.0E-100 is written 0.10000000-099). Such a field would be
% read as two numbers; this puts the E back ("0.10000000E-099").
%
% Part of sphysics-rs matlab-compat. GPL-3.0-or-later.

  s = regexprep (s, '(\d)([+-]\d{3})(?=\s|$)', '$1E$2');
end
