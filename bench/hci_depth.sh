#!/usr/bin/env bash
# Depth estimation on the HCI scene against its ground truth (docs/depth.md): `lsfield depth`
# writes the centre view's disparity, bench/hci_metrics.py scores it with the benchmark's
# BadPix(0.07) and MSE x 100 (numpy, independent of the estimator), and the wall time of the
# estimate alone (the light field already packed) is printed beside them.
# usage: bench/hci_depth.sh [BUILD] [THREADS]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
threads=${2:-2}
data=${LIGHTSHOP_DATA:-../shared/data}/hci-antinous-9x9-512
[ -d "$data" ] || { echo "skipped: $data is absent"; exit 0; }
python=/usr/bin/python3
[ -x "$python" ] || python=python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/lsfield-cli/lsfield" import hci "$data" -o "$tmp/hci.lsf" >/dev/null
/usr/bin/time -f "%e %U" -o "$tmp/time" \
  "$build/lsfield-cli/lsfield" depth "$tmp/hci.lsf" -o "$tmp/disp.pfm" --threads "$threads"
read -r wall user <"$tmp/time"
echo "lsfield depth, $threads threads: $wall s wall, $user s CPU"
"$python" bench/hci_metrics.py "$tmp/disp.pfm" "$data/gt_disp_lowres.pfm"
"$python" bench/hci_metrics.py "$tmp/disp.pfm" "$data/gt_disp_lowres.pfm" --boundary 0 | sed 's/^/whole image: /'
