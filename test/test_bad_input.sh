#!/usr/bin/env bash
# Every class of bad input to an experiment main gives exactly one line on
# stderr naming the option (or file) and what is accepted, exit status 2, and
# leaves no output behind (no trials.csv, summary.json, replications/ or
# temporary files; not even the output folder).
# Usage: test_bad_input.sh DOUBLE_INTEGRATOR_CMAC
source "$(dirname "$0")/support/shell_test.sh" bad-input "$1"

# expect STATUS REGEX ARGS...: run the main with -o out plus ARGS (short runs).
expect() {
  local status=$1 pattern=$2
  shift 2
  rm -rf out
  timeout 20 "$main" -o out "$@" >stdout.txt 2>stderr.txt
  local rc=$?
  local lines
  lines=$(wc -l <stderr.txt)
  local line
  line=$(cat stderr.txt)
  local ok=1
  [[ $rc -eq $status ]] || { echo "FAIL [$*]: exit status $rc, expected $status"; ok=0; }
  [[ $lines -eq 1 ]] || { echo "FAIL [$*]: $lines lines on stderr, expected 1"; ok=0; }
  [[ $line =~ ^$name:\ error:\ $pattern ]] || { echo "FAIL [$*]: message '$line' does not match '$pattern'"; ok=0; }
  [[ ! -s stdout.txt ]] || { echo "FAIL [$*]: wrote to stdout"; ok=0; }
  if [[ -e out ]]; then
    echo "FAIL [$*]: left output behind: $(find out | tr '\n' ' ')"
    ok=0
  fi
  if [[ -n $(find . -name '*.tmp.*' -o -name 'trials.csv' -o -name 'summary.json') ]]; then
    echo "FAIL [$*]: partial files: $(find . -name '*.tmp.*' -o -name 'trials.csv' -o -name 'summary.json')"
    ok=0
  fi
  if [[ $ok -eq 1 ]]; then
    echo "ok   [$*]: $line"
  else
    failures=$((failures + 1))
  fi
}

R="\(see --help\)$"
# unknown option
expect 2 "unrecognised option '--bogus' $R" --bogus 1
# SARSA parameters
expect 2 "sarsa.alpha = 0 is out of range; accepted: alpha > 0 $R" --sarsa.alpha 0
expect 2 "sarsa.alpha = -1 is out of range; accepted: alpha > 0 $R" --sarsa.alpha -1
expect 2 "sarsa.alpha = nan is out of range; accepted: alpha > 0 $R" --sarsa.alpha nan
expect 2 "sarsa.gamma = 1.5 is out of range; accepted: \[0, 1\] $R" --sarsa.gamma 1.5
expect 2 "sarsa.gamma = -0.1 is out of range; accepted: \[0, 1\] $R" --sarsa.gamma -0.1
expect 2 "sarsa.lambda = -0.1 is out of range; accepted: \[0, 1\] $R" --sarsa.lambda -0.1
expect 2 "sarsa.lambda = 2 is out of range; accepted: \[0, 1\] $R" --sarsa.lambda 2
expect 2 "sarsa.epsilon = 2 is out of range; accepted: \[0, 1\] $R" --sarsa.epsilon 2
expect 2 "sarsa.epsilon = -1 is out of range; accepted: \[0, 1\] $R" --sarsa.epsilon -1
# counts
expect 2 "replications = 0 is not accepted; accepted: 1 to 1000000 $R" --replications 0
expect 2 "replications = -1 is not accepted; accepted: 1 to 1000000 $R" --replications -1
expect 2 "trials = 0 is not accepted; accepted: 1 to 100000000 $R" --trials 0
expect 2 "trials = -3 is not accepted; accepted: 1 to 100000000 $R" --trials -3
expect 2 "sarsa.action_levels = 0 is not accepted; accepted: 1 to 100000 $R" --sarsa.action_levels 0
expect 2 "sarsa.action_levels = -2 is not accepted; accepted: 1 to 100000 $R" --sarsa.action_levels -2
expect 2 "cmac.intervals = 0 is not accepted; accepted: 1 to 100000 $R" --cmac.intervals 0
expect 2 "cmac.intervals = -1 is not accepted; accepted: 1 to 100000 $R" --cmac.intervals -1
expect 2 "max_steps = 0 is not accepted; accepted: 1 to 100000000 $R" --max_steps 0
expect 2 "the argument \('99999999999'\) for option '--trials' is invalid $R" --trials 99999999999
# environment
expect 2 "double_integrator.a_min = 1 is out of range; accepted: < a_max = 1 $R" --double_integrator.a_min 1 --double_integrator.a_max 1
expect 2 "double_integrator.a_min = 2 is out of range; accepted: < a_max = -2 $R" --double_integrator.a_min 2 --double_integrator.a_max -2
expect 2 "double_integrator.dt = 0 is out of range; accepted: > 0 $R" --double_integrator.dt 0
expect 2 "double_integrator.failure_penalty = -0.25 is out of range; accepted: >= 0 $R" --double_integrator.failure_penalty -0.25
# skewing exponents (checked when the agent is built: still before any output)
expect 2 "skew_exponents: '0' is not accepted; accepted: numbers > 0, comma-separated $R" \
  --skewing nonuniform --skew_exponents 3,0,2
expect 2 "skew_exponents: '-2' is not accepted; accepted: numbers > 0, comma-separated $R" \
  --skewing nonuniform --skew_exponents 3,-2,2
expect 2 "skew_exponents = 3,2 needs 3 values \(one per state variable and the action\) $R" \
  --skewing nonuniform --skew_exponents 3,2
# tilings over a variable that does not exist
expect 2 "cmac.tilings: no variable 'q' \(variables: p, v, a\) $R" --cmac.tilings "12:p,q"
# bad number on the command line
expect 2 "the argument \('abc'\) for option '--sarsa.alpha' is invalid $R" --sarsa.alpha abc
# malformed INI files
printf 'trials = x\n' >bad_number.ini
expect 2 "config file 'bad_number.ini': the argument \('x'\) for option 'trials' is invalid $R" --config bad_number.ini
printf '[sarsa]\nalpha = 0.1x\n' >bad_number2.ini
expect 2 "config file 'bad_number2.ini': the argument \('0.1x'\) for option 'sarsa.alpha' is invalid $R" \
  --config bad_number2.ini
printf 'foo = 1\n' >unknown_key.ini
expect 2 "config file 'unknown_key.ini': unrecognised option 'foo' $R" --config unknown_key.ini
printf '[sarsa]\nalfa = 0.1\n' >unknown_key2.ini
expect 2 "config file 'unknown_key2.ini': unrecognised option 'sarsa.alfa' $R" --config unknown_key2.ini
printf 'trials = 1\ntrials = 2\n' >duplicate_key.ini
expect 2 "config file 'duplicate_key.ini': option 'trials' cannot be specified more than once $R" \
  --config duplicate_key.ini
printf '[sarsa]\nalpha = 0.1\nalpha = 0.2\n' >duplicate_key2.ini
expect 2 "config file 'duplicate_key2.ini': option 'sarsa.alpha' cannot be specified more than once $R" \
  --config duplicate_key2.ini
printf '[[garbage\n' >bad_line.ini
expect 2 "config file 'bad_line.ini': the options configuration file contains an invalid line '\[\[garbage' $R" \
  --config bad_line.ini
# a value holding one of program_options' own placeholders (found by fuzzing:
# formatting its error message looped forever)
printf 'trials = %%value%%\n' >placeholder.ini
expect 2 "config file 'placeholder.ini', line 1: the character '%' is not accepted in option names or values $R" \
  --config placeholder.ini
expect 2 "argument '%value%': the character '%' is not accepted in option names or values $R" --trials '%value%'
printf 'trials = 0\n' >out_of_range.ini
expect 2 "trials = 0 is not accepted; accepted: 1 to 100000000 $R" --config out_of_range.ini
# missing config file, or a folder given as one
expect 2 "cannot read config file 'missing.ini' $R" --config missing.ini
mkdir -p a_folder.ini
expect 2 "config file 'a_folder.ini' is a folder; accepted: an INI file $R" --config a_folder.ini
# extra words on the command line (a second value, an unquoted path with a space)
expect 2 "argument '0.9' is not accepted; accepted: options as --name value \(quote a value that holds spaces\) $R" \
  --sarsa.alpha 0.1 0.9
expect 2 "argument 'run' is not accepted; accepted: options as --name value \(quote a value that holds spaces\) $R" \
  --save-agent my run
# bytes that are not UTF-8 (summary.json records every value as JSON text)
expect 2 "save-agent: the value is not UTF-8 \(byte 0xff at offset 1\); accepted: UTF-8 text $R" --save-agent $'a\xffb.txt'
expect 2 "load-agent: the value is not UTF-8 \(byte 0xc3 at offset 0\); accepted: UTF-8 text $R" --load-agent $'\xc3('
expect 2 "config: the value is not UTF-8 \(byte 0xfe at offset 0\); accepted: UTF-8 text $R" --config $'\xfe.ini'
printf '[cmac]\ntilings = 12:p,\xff\n' >latin1.ini
expect 2 "cmac.tilings: the value is not UTF-8 \(byte 0xff at offset 5\); accepted: UTF-8 text $R" --config latin1.ini
# what is not a regular file, or too large to be a configuration
mkfifo fifo.ini
expect 2 "config file 'fifo.ini' is not a regular file; accepted: an INI file $R" --config fifo.ini
expect 2 "config file '/dev/zero' is not a regular file; accepted: an INI file $R" --config /dev/zero
head -c 2000000 /dev/zero | tr '\0' '#' >huge.ini
expect 2 "config file 'huge.ini' holds 2000000 bytes; accepted: an INI file of at most 1048576 bytes $R" --config huge.ini
expect 2 "--load-agent: agent file 'fifo.ini': is not a regular file $R" --load-agent fifo.ini
# a byte-order mark is skipped; NUL and other control characters are named
printf '\xef\xbb\xbftrials = 0\n' >bom.ini
expect 2 "trials = 0 is not accepted; accepted: 1 to 100000000 $R" --config bom.ini
printf 'trials = 1\0x\n' >nul.ini
expect 2 "config file 'nul.ini', line 1: the control character 0x00 is not accepted; accepted: text $R" --config nul.ini
# a control character in a value is shown escaped: the message stays one line
expect 2 "skew_normalisation = ra\\\\x0aw is not accepted; accepted: range, raw $R" --skew_normalisation $'ra\nw'
# --save-agent: checked before the run (not after it, with the agents lost)
expect 2 "save-agent = a_folder.ini is a folder; accepted: a file in a folder that can be created and written $R" \
  --save-agent a_folder.ini
expect 2 "save-agent = /proc/rli_forbidden/a.txt: cannot create the folder \(No such file or directory\); accepted: a file in a folder that can be created and written $R" \
  --save-agent /proc/rli_forbidden/a.txt
expect 2 "save-agent = out/trials.csv is a result file of this run; accepted: a file outside out/ $R" --save-agent out/trials.csv
expect 2 "save-agent = out/./summary.json is a result file of this run; accepted: a file outside out/ $R" \
  --save-agent out/./summary.json
expect 2 "save-agent = out/replications/r0.csv is a result file of this run; accepted: a file outside out/ $R" \
  --save-agent out/replications/r0.csv
# an output folder that cannot be created (tests run as root: use a path under a regular file)
: >regular_file
rm -rf out
"$main" --replications 1 --trials 1 -o regular_file/sub >stdout.txt 2>stderr.txt
rc=$?
msg=$(cat stderr.txt)
want="$name: error: output = regular_file/sub: cannot create the folder (Not a directory); accepted: a folder that can be created and written (see --help)"
if [[ $rc -eq 2 && $msg == "$want" && $(wc -l <stderr.txt) -eq 1 && ! -s stdout.txt && -f regular_file && ! -s regular_file ]]; then
  echo "ok   [-o regular_file/sub]: $msg"
else
  echo "FAIL [-o regular_file/sub]: exit $rc, '$msg'"
  failures=$((failures + 1))
fi
"$main" --replications 1 --trials 1 -o /proc/rli_forbidden/x >stdout.txt 2>stderr.txt
rc=$?
msg=$(cat stderr.txt)
if [[ $rc -eq 2 && $msg =~ ^$name:\ error:\ output\ =\ /proc/rli_forbidden/x:\ cannot\ create\ the\ folder && $(wc -l <stderr.txt) -eq 1 ]]; then
  echo "ok   [-o /proc/rli_forbidden/x]: $msg"
else
  echo "FAIL [-o /proc/rli_forbidden/x]: exit $rc, '$msg'"
  failures=$((failures + 1))
fi

# A name too long for the file system: the folders created on the way are removed.
long=$(printf 'x%.0s' $(seq 1 300))
"$main" --replications 1 --trials 1 -o "new_parent/sub/$long" >stdout.txt 2>stderr.txt
rc=$?
msg=$(cat stderr.txt)
if [[ $rc -eq 2 && $msg == *"cannot create the folder (File name too long)"* && ! -e new_parent ]]; then
  echo "ok   [-o new_parent/sub/x...x]: exit 2, nothing left"
else
  echo "FAIL [-o new_parent/sub/x...x]: exit $rc, '$msg'; left: $(ls -d new_parent 2>/dev/null)"
  failures=$((failures + 1))
fi

# A good run for contrast: exit 0, trials.csv and summary.json, nothing else.
rm -rf out
if "$main" --replications 2 --trials 2 -o out >stdout.txt 2>stderr.txt && [[ -f out/trials.csv && -f out/summary.json ]] &&
  [[ $(ls -A out | tr '\n' ' ') == "summary.json trials.csv " ]]; then
  echo "ok   [good run]: $(ls -A out | tr '\n' ' ')"
else
  echo "FAIL [good run]: $(cat stderr.txt); $(ls -A out 2>/dev/null | tr '\n' ' ')"
  failures=$((failures + 1))
fi

finish
