function fh = sph_core_function (name)
% SPH_CORE_FUNCTION  Handle to Octave's own NAME.m that this folder shadows.
%
%   fh = sph_core_function('colorbar')
%
% getframe.m and colorbar.m of this folder shadow Octave's functions of the
% same name. To still call the original, a symbolic link (a copy where links
% are impossible) named sph_core_NAME.m pointing at Octave's NAME.m is made
% in a private temporary folder that is appended to the END of the path;
% the returned handle calls it. Removing this folder from the path to reach
% the original does not work: the original's callbacks (e.g. colorbar's
% listeners) later fail to find its subfunctions. The temporary folder is
% removed when Octave exits (sph_core_cleanup).
%
% Part of sphysics-rs matlab-compat. GPL-3.0-or-later.

  alias = ['sph_core_' name];
  if (exist (alias, 'file') ~= 2)
    core = '';
    fcndir = __octave_config_info__ ('fcnfiledir');
    dirs = strsplit (path (), pathsep ());
    for k = 1:numel (dirs)
      d = dirs{k};
      if (strncmp (d, fcndir, numel (fcndir)) && exist (fullfile (d, [name '.m']), 'file'))
        core = fullfile (d, [name '.m']);
        break;
      end
    end
    if (isempty (core))
      error ('sph_core_function: Octave has no %s.m under %s', name, fcndir);
    end
    tmp = fullfile (tempdir (), sprintf ('sph-matlab-compat-%d', getpid ()));
    if (~exist (tmp, 'dir'))
      mkdir (tmp);
      atexit ('sph_core_cleanup');
    end
    link = fullfile (tmp, [alias '.m']);
    if (~exist (link, 'file'))
      err = symlink (core, link);
      if (err ~= 0)
        copyfile (core, link);
      end
    end
    addpath (tmp, '-end');
  end
  % the linked file still says "function ... = NAME": Octave warns once
  state = warning ('off', 'Octave:function-name-clash');
  fh = str2func (alias);
  warning (state);
end
