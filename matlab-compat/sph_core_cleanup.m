function sph_core_cleanup ()
% SPH_CORE_CLEANUP  Remove the temporary folder of sph_core_function.
%
% Registered with atexit by sph_core_function; removes the links to
% Octave's own functions it made for this Octave process.
%
% Part of sphysics-rs matlab-compat. GPL-3.0-or-later.

  tmp = fullfile (tempdir (), sprintf ('sph-matlab-compat-%d', getpid ()));
  if (exist (tmp, 'dir'))
    rmpath (tmp);
    confirm_recursive_rmdir (false, 'local');
    rmdir (tmp, 's');
  end
end
