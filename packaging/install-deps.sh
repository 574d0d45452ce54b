#!/usr/bin/env bash
# Installs every Debian 12 package NeSyPlan builds, tests and runs with.
# Idempotent and non-interactive: packages already present are skipped by apt,
# and nothing is installed when the whole list is already there.
set -euo pipefail

packages=(
  # build tools
  cmake ninja-build ccache g++ clang-14 libclang-rt-14-dev clang-format
  # Qt 6 (Widgets GUI, Qt Test, Linguist)
  qt6-base-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libqt6opengl6-dev qt6-svg-dev
  libgl-dev libgl1-mesa-dri libglx-mesa0 libegl-mesa0 fonts-dejavu-core libxkbcommon-dev
  # core libraries
  libeigen3-dev libompl-dev libfcl-dev libassimp-dev liburdfdom-dev libtinyxml-dev libconsole-bridge-dev
  libcurl4-openssl-dev libssl-dev
  nlohmann-json3-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev libpng-dev
  libcli11-dev libfmt-dev libcpp-httplib-dev libabsl-dev libdtl-dev
  # the .deb (cpack; dpkg-shlibdeps computes Depends) and its test (tests/packaging)
  dpkg-dev file desktop-file-utils shared-mime-info
  # headless GUI runs and screenshots
  xvfb xauth
  # Korean UI text (the operator window ships a Korean translation): the font, and Qt's own
  # translations (qtbase_ko.qm: standard buttons, file dialogs), which nesyplan-operator --lang ko
  # and the GUI suites that walk in Korean load
  fonts-nanum qt6-translations-l10n
  # the English word list the simulated LLM's typo tolerance is checked against (tst_llm_sim_goals)
  wamerican
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
