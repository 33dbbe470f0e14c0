function M = moviein (n, varargin)
% MOVIEIN  Preallocate a movie of N frames (removed from MATLAB, never in Octave).
%
%   M = moviein(N)            1-by-N struct array of empty frames
%   M = moviein(N, H, RECT)   the same; H and RECT are accepted and ignored
%
% The frames have the fields of a getframe result (cdata, colormap), so
% M(:,k) = getframe(gcf) works. SPHYSICS2D_Plot.m preallocates its movie
% with moviein (one frame per PART file) before its frame loop.
%
% Part of sphysics-rs matlab-compat. GPL-3.0-or-later.

  if (nargin < 1 || ~isnumeric (n) || ~isscalar (n) || n < 0 || n ~= fix (n))
    error ('moviein: N must be a non-negative integer');
  end
  M = repmat (struct ('cdata', [], 'colormap', []), 1, n);
end
