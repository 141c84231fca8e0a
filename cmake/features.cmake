# The optional features and the run-time programs the commands and tests use, each reported at
# configure time in one line: on, or off with the Debian package that turns it on (all of them
# are on the list in scripts/deps.sh, which installs them). A missing package is said
# here, not discovered by a failing test.

# swarmsim_feature(LABEL ON PACKAGES...): "swarmsim: LABEL: on", or "off (apt-get install ...)".
function(swarmsim_feature label on)
  if(on)
    message(STATUS "swarmsim: ${label}: on")
  else()
    list(JOIN ARGN " " packages)
    message(STATUS "swarmsim: ${label}: off (apt-get install ${packages})")
  endif()
endfunction()

# Programs the commands start at run time and the tests run.
find_program(SWARMSIM_FFMPEG ffmpeg)
find_program(SWARMSIM_FFPROBE ffprobe)
find_program(SWARMSIM_GNUPLOT gnuplot)
find_program(SWARMSIM_MPIRUN NAMES mpirun mpiexec)
find_program(SWARMSIM_MUJOCO_COMPILE mujoco-compile)

swarmsim_feature("pagmo peers (pagmo-pso, -abc, -sade, -de, -cmaes, recommended)" "${SWARMSIM_WITH_PAGMO}" libpagmo-dev)
swarmsim_feature("OMPL peer (ompl-rrtstar)" "${SWARMSIM_WITH_OMPL}" libompl-dev)
swarmsim_feature("MPI campaigns (mpirun -n K swarmsim campaign)" "${SWARMSIM_WITH_MPI}" libopenmpi-dev openmpi-bin)
if(SWARMSIM_WITH_MPI AND NOT SWARMSIM_MPIRUN)
  message(STATUS "swarmsim: mpirun: not found, MPI campaigns and their test cannot run (apt-get install openmpi-bin)")
endif()
swarmsim_feature("video and posters (OSMesa, fly --video/--poster)" "${SWARMSIM_OSMESA_LIBRARY}" libosmesa6-dev)
swarmsim_feature("video encoding (ffmpeg, ffprobe)" "${SWARMSIM_FFMPEG}" ffmpeg)
swarmsim_feature("campaign and bench figures (gnuplot)" "${SWARMSIM_GNUPLOT}" gnuplot-nox)
swarmsim_feature("man page by help2man (else a plain page)" "${SWARMSIM_HELP2MAN}" help2man)
if(SWARMSIM_BUILD_TESTS)
  swarmsim_feature("scene.xml checked by MuJoCo's own compiler (a test)" "${SWARMSIM_MUJOCO_COMPILE}" libmujoco-samples)
endif()
