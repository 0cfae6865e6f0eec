# Shared by start.sh and test.sh: Debian packages and the CMake build.
GS_PACKAGES="build-essential cmake pkg-config libfreetype-dev libglfw3-dev libglm-dev libopenimageio-dev
  libegl-dev libegl-mesa0 libgl1-mesa-dri libepoxy-dev libimgui-dev libgtest-dev libgmock-dev googletest
  libbenchmark-dev nlohmann-json3-dev libstb-dev xvfb xauth libharfbuzz-dev libfribidi-dev libharfbuzz-bin
  fonts-dejavu-core fonts-liberation2 fonts-freefont-ttf fonts-urw-base35 fonts-cantarell
  clang libclang-rt-14-dev"

gs_install_packages() {
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    # Skip apt when everything is already installed (a warm machine).
    local missing
    missing=$(dpkg-query -W -f='${Package} ${Status}\n' $GS_PACKAGES 2>/dev/null | grep -vc "install ok installed" || true)
    if [ "$missing" != "0" ] || ! dpkg-query -W $GS_PACKAGES >/dev/null 2>&1; then
        $sudo apt-get update
        DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends $GS_PACKAGES
    fi
}

gs_build() {  # DIR [TARGET...]: configure DIR (Release) and build the targets, or everything
    local dir=$1; shift
    cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release
    if [ $# -gt 0 ]; then cmake --build "$dir" -j"$(nproc)" --target "$@"
    else cmake --build "$dir" -j"$(nproc)"; fi
}
