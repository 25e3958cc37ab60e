#!/bin/sh
# Runs the seven paper cases with the rotorsim binary $1 into $2/<case> (for compare_summaries.py).
set -e
bin=$1; out=$2
for c in fig5-lateral fig6-lateral-rub fig7-torsion-tuned fig8-torsion-stiff \
         fig9-torsion-stiff-rub fig10-cross-coupled fig11-cross-coupled-rub; do
  "$bin" run --quiet --paper-case "$c" -o "$out/$c" --force > /dev/null
done
