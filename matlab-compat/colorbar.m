function varargout = colorbar (varargin)
% COLORBAR  Octave's colorbar, also accepting MATLAB's old 'horiz' and 'vert'.
%
%   colorbar('horiz')  same as colorbar('southoutside') (horizontal, below)
%   colorbar('vert')   same as colorbar('eastoutside')  (vertical, right)
%   colorbar(...)      anything else is passed on unchanged
%
% SHADOWS Octave's colorbar.m, which rejects 'horiz' with "colorbar:
% PROP/VAL inputs must occur in pairs". SPHYSICS2D_Plot_Magnitude.m calls
% cb = colorbar('horiz') and then sets the bar's 'Xtick'/'Xticklabel'. Only
% a 'horiz'/'horizontal'/'vert'/'vertical' in a location position is
% rewritten (never a property value); then Octave's own colorbar is called
% through sph_core_function, so its behaviour is otherwise untouched.
%
% Part of sphysics-rs matlab-compat. GPL-3.0-or-later.

  args = varargin;
  k = 1;
  while (k <= numel (args))
    a = args{k};
    if (~ischar (a))
      k = k + 1;                  % axes handle
      continue;
    end
    switch (lower (a))
      case {'horiz', 'horizontal'}
        args{k} = 'southoutside';
        k = k + 1;
      case {'vert', 'vertical'}
        args{k} = 'eastoutside';
        k = k + 1;
      case {'peer'}
        k = k + 2;
      case {'off', 'on', 'hide', 'show', 'delete', 'north', 'south', 'east', ...
            'west', 'northoutside', 'southoutside', 'eastoutside', ...
            'westoutside'}
        k = k + 1;
      otherwise
        k = k + 2;                % property name and its value
    end
  end

  if (~exist ('OCTAVE_VERSION', 'builtin'))
    error ('colorbar: this shim is for Octave; in MATLAB remove matlab-compat from the path');
  end
  core = sph_core_function ('colorbar');
  state = warning ('off', 'Octave:function-name-clash');
  try
    if (nargout > 0)
      [varargout{1:nargout}] = core (args{:});
    else
      core (args{:});
    end
  catch err
    warning (state);
    rethrow (err);
  end
  warning (state);
end
