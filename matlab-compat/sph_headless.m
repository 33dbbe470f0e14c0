function sph_headless (mode)
% SPH_HEADLESS  Make figures render off screen, for use without a display.
%
%   sph_headless          switch to headless plotting now
%   sph_headless('auto')  only when there is no display (no DISPLAY or
%                         WAYLAND_DISPLAY on Unix) or env SPH_HEADLESS=1;
%                         this is what PKG_ADD calls on addpath in Octave.
%
% What it sets (root defaults survive the 'clear all' / 'close all' the
% SPHysics routines start with):
%   DefaultFigureVisible off            new figures are not shown
%   DefaultFigurePaperPositionMode manual
%                                       print uses the paper size, not the
%                                       window size (which is meaningless
%                                       without a screen: ScreenSize 1x1)
% and in Octave additionally:
%   graphics_toolkit gnuplot            the only toolkit without a display
%   GNUTERM=unknown (if GNUTERM unset)  figure(h) makes a figure visible
%                                       again; gnuplot then draws it nowhere
%                                       instead of as ASCII art on stdout
%   warning off Octave:gnuplot-graphics
% Printing (print -dpng/-djpeg, and the getframe of this folder) is not
% affected by any of these: it always renders to a file.
%
% Part of sphysics-rs matlab-compat. GPL-3.0-or-later.

  if (nargin < 1)
    mode = 'force';
  end
  if (strcmp (mode, 'auto'))
    forced = strcmp (getenv ('SPH_HEADLESS'), '1');
    has_display = ~isunix () || ismac () || ~isempty (getenv ('DISPLAY')) ...
                  || ~isempty (getenv ('WAYLAND_DISPLAY'));
    if (~forced && has_display)
      return;
    end
  end
  set (0, 'DefaultFigureVisible', 'off');
  set (0, 'DefaultFigurePaperPositionMode', 'manual');
  if (exist ('OCTAVE_VERSION', 'builtin'))
    warning ('off', 'Octave:gnuplot-graphics');
    if (any (strcmp (available_graphics_toolkits (), 'gnuplot')))
      graphics_toolkit ('gnuplot');
    end
    if (isempty (getenv ('GNUTERM')))
      setenv ('GNUTERM', 'unknown');
    end
  end
end
