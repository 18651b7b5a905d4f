# Sourced by tools/build and tools/test-sanitize (with $root set): compile through ccache when it
# is installed (tools/setup installs it), unless POPSIM_CCACHE=off. Paths on the compile commands
# are rewritten relative to the checkout (CCACHE_BASEDIR) and the working folder is not hashed
# (CCACHE_NOHASHDIR), so that two checkouts of the same commit, a developer's and CI's clean
# clone, share the cache. ccache returns an object only for the same preprocessed source, flags
# and compiler, so a build from the cache is the same build, only sooner.
popsim_launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=)
if [ "${POPSIM_CCACHE:-on}" != off ] && command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=$root CCACHE_NOHASHDIR=true
  popsim_launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
