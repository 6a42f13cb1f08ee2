#!/usr/bin/env bash
# Checkpoints and agent files under resume: an interrupted --save-agent run
# resumes to the same agent file; a changed byte, a hand edit or a replaced
# --load-agent file is refused; CRLF line ends are read.
# Usage: test_checkpoints.sh DOUBLE_INTEGRATOR_CMAC
source "$(dirname "$0")/support/shell_test.sh" checkpoint "$1"
args=(--replications 20 --trials 200 --threads 1)

# interrupt OUT ARGS...: start a run, SIGINT it once 3 replications are kept.
interrupt() {
  local out=$1
  shift
  "$main" "$@" -o "$out" >"$out.out" 2>"$out.err" &
  local pid=$!
  for _ in $(seq 1 400); do
    [[ $(find "$out/replications" -name 'r*.csv' 2>/dev/null | wc -l) -ge 3 ]] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.02
  done
  kill -INT "$pid" 2>/dev/null
  wait "$pid"
}

# flip FILE OFFSET BIT: invert one bit in place.
flip() {
  local byte
  byte=$(od -An -tu1 -j "$2" -N1 "$1" | tr -d ' ')
  printf "\\$(printf '%03o' $((byte ^ (1 << $3))))" | dd of="$1" bs=1 seek="$2" conv=notrunc 2>/dev/null
}

# Reference runs, uninterrupted.
"$main" "${args[@]}" -o ref --save-agent ref_agents.txt >/dev/null 2>&1 || bad "[reference] run failed"

# 1. An interrupted --save-agent run resumes with its printed command.
interrupt A "${args[@]}" --save-agent A_agents.txt
rc=$?
resume=$(sed -n "s/^$name: to resume: //p" A.err)
if [[ $rc -eq 130 && -n $resume ]]; then
  $resume >A2.out 2>A2.err
  rc=$?
  if [[ $rc -eq 0 ]] && cmp -s A/trials.csv ref/trials.csv && cmp -s A_agents.txt ref_agents.txt; then
    ok "[--save-agent resumed] exit 0, trials.csv and the agent file identical to an uninterrupted run's"
  else
    bad "[--save-agent resumed] exit $rc: $(tail -1 A2.err)"
  fi
else
  bad "[--save-agent interrupted] exit $rc, hint '$resume'"
fi

# Checkpoints to damage: an interrupted run without --save-agent.
interrupt B "${args[@]}"
cp -r B B.kept
# restore; try CMD...: put the kept checkpoints back, resume, expect exit 2 naming r0.csv.
try() {
  local label=$1 pattern=$2
  shift 2
  "$main" "${args[@]}" "$@" -o B --resume >B.out 2>B.err
  local rc=$?
  local msg
  msg=$(tr '\r' '\n' <B.err | grep -a 'error:')
  if [[ $rc -eq 2 && $msg =~ $pattern && ! -e B/trials.csv ]]; then
    ok "[$label] $msg"
  else
    bad "[$label] exit $rc: $msg"
  fi
  rm -rf B && cp -r B.kept B
}
# --save-agent on a resume whose checkpoints hold no agent
try "--save-agent over checkpoints without agents" \
  "^$name: error: --resume --save-agent: 'B/replications/r0.csv' holds no agent" --save-agent B_agents.txt
# every single-bit flip in a sample of bytes of r0.csv
size=$(stat -c %s B/replications/r0.csv)
missed=0
for offset in $(seq 0 $((size / 23)) $((size - 1))); do
  flip B/replications/r0.csv "$offset" $((offset % 8))
  if "$main" "${args[@]}" -o B --resume >/dev/null 2>&1; then missed=$((missed + 1)); fi
  rm -rf B && cp -r B.kept B
done
[[ $missed -eq 0 ]] && ok "[bit flips] each of 23 flips refused" || bad "[bit flips] $missed of 23 flips accepted"
# hand edits that keep the format: a cost set to nan, another cost
sed -i '0,/^1,/s/^1,\([0-9]*\),[^,]*,/1,\1,nan,/' B/replications/r0.csv
try "cost set to nan" "^$name: error: 'B/replications/r0.csv' is damaged \(line [0-9]+: the checksum does not match"
sed -i '0,/^1,/s/^1,\([0-9]*\),[^,]*,/1,\1,0x1p+0,/' B/replications/r0.csv
try "cost edited" "^$name: error: 'B/replications/r0.csv' is damaged \(line [0-9]+: the checksum does not match"

# 16. CRLF line ends (a checkpoint copied through Windows) are read.
sed -i 's/$/\r/' B/replications/r0.csv
"$main" "${args[@]}" -o B --resume >B.out 2>B.err
rc=$?
if [[ $rc -eq 0 ]] && cmp -s B/trials.csv ref/trials.csv; then
  ok "[CRLF checkpoint] read; trials.csv identical"
else
  bad "[CRLF checkpoint] exit $rc: $(grep -a error: B.err)"
fi
rm -rf B && cp -r B.kept B

# 12. A --load-agent file replaced at the same path is another start.
cp ref_agents.txt load.txt
interrupt C "${args[@]}" --load-agent load.txt
"$main" --replications 20 --trials 100 -o other --save-agent other_agents.txt >/dev/null 2>&1
rm -f load.txt && mv other_agents.txt load.txt
"$main" "${args[@]}" --load-agent load.txt -o C --resume >C.out 2>C.err
rc=$?
if [[ $rc -eq 2 ]] && grep -q "^$name: error: --resume: 'C/replications/r[0-9]*.csv' was written by another configuration (load-agent = crc32:" C.err; then
  ok "[--load-agent replaced] $(cat C.err)"
else
  bad "[--load-agent replaced] exit $rc: $(grep -a error: C.err)"
fi

# A damaged agent file: a flipped bit and a CRLF copy.
cp ref_agents.txt flipped.txt
flip flipped.txt $(($(stat -c %s flipped.txt) / 2)) 2
"$main" "${args[@]}" --load-agent flipped.txt -o D >D.out 2>D.err
rc=$?
msg=$(cat D.err)
[[ $rc -eq 2 && $msg == "$name: error: --load-agent: agent file 'flipped.txt': is damaged: the checksum does not match (the file was changed after it was saved) (see --help)" && ! -e D ]] &&
  ok "[agent file bit flip] $msg" || bad "[agent file bit flip] exit $rc: $msg"
sed 's/$/\r/' ref_agents.txt >crlf_agents.txt
"$main" "${args[@]}" --load-agent crlf_agents.txt -o E >/dev/null 2>E.err
rc=$?
"$main" "${args[@]}" --load-agent ref_agents.txt -o F >/dev/null 2>&1
[[ $rc -eq 0 ]] && cmp -s <(grep -v '^#' E/trials.csv) <(grep -v '^#' F/trials.csv) && ok "[CRLF agent file] read" || bad "[CRLF agent file] exit $rc: $(grep -a error: E.err)"

finish
