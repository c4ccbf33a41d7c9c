#!/usr/bin/env bash
# Every document the repository names is in the repository.
#
#   check_doc_references.sh REPOSITORY_ROOT
#
# Fails (exit 1), printing file:line and what is missing, when
# - a reference of the form docs/<file> in code, scripts, parameter files,
#   CMake files or markdown names a file that does not exist; a reference
#   "docs/<file>.md section N" needs a heading numbered N there, one
#   "docs/<file>.md, Some Heading" a heading that starts with those words,
#   and one with a #anchor a heading of that anchor;
# - a relative markdown link [text](path) or [text](path#anchor) in a
#   markdown file does not resolve inside the repository, or its anchor
#   names no heading of the target;
# - any text file names one of the three briefing files this project once
#   sent its readers to outside the repository (their names are spelled in
#   pieces below, so that this script does not name them itself).
# Top-level build*/ and output/ (generated) and .git are not searched.
# Exit 2 on wrong usage.
set -uo pipefail

if (($# != 1)) || [[ ! -d $1 ]]; then
  echo "usage: $0 REPOSITORY_ROOT" >&2
  exit 2
fi
cd "$1" || exit 2
export LC_ALL=C
root=$(pwd -P)

failures=0
fail() {
  printf '%s\n' "$1"
  failures=$((failures + 1))
}

# Every file of the repository, NUL-separated, without the excluded trees.
list_files() {
  find . \( -name .git -o -path './build*' -o -path ./output \) -prune -o -type f -print0
}

# Files that can hold a reference: code, scripts, parameter files, CMake, markdown.
mapfile -d '' reference_files < <(
  list_files | while IFS= read -r -d '' file; do
    case ${file##*/} in
    CMakeLists.txt | *.cmake | *.md | *.h | *.hh | *.hpp | *.cc | *.cpp | *.cxx | *.c | *.py | *.sh | \
      *.prm | *.geo | *.txt | *.in)
      printf '%s\0' "${file#./}"
      ;;
    *)
      # Extensionless scripts (.ci/run): a shebang.
      if [[ ${file##*/} != *.* && $(head -c 2 "$file" 2>/dev/null) == '#!' ]]; then
        printf '%s\0' "${file#./}"
      fi
      ;;
    esac
  done
)

# The headings of a markdown file outside fenced code, one per line:
# "slug<TAB>text", the slug as GitHub makes it (lower case, punctuation
# dropped, spaces to hyphens, -1, -2, ... for repeats), the text without the
# leading #s and with backticks removed.
declare -A heading_cache
headings_of() {
  local file=$1
  if [[ -z ${heading_cache[$file]+set} ]]; then
    heading_cache[$file]=$(awk '
      /^[ ]*(```|~~~)/ { fenced = !fenced; next }
      fenced { next }
      /^#+[ \t]/ && match($0, /^#+/) && RLENGTH <= 6 {
        text = $0
        sub(/^#+[ \t]+/, "", text)
        sub(/[ \t]+#*[ \t]*$/, "", text)
        gsub(/`/, "", text)
        slug = tolower(text)
        gsub(/[^a-z0-9 _-]/, "", slug)
        gsub(/ /, "-", slug)
        if (slug in seen) { seen[slug]++; slug = slug "-" seen[slug] } else seen[slug] = 0
        print slug "\t" text
      }' "$file")
  fi
  printf '%s\n' "${heading_cache[$file]}"
}

has_anchor() { # file anchor
  headings_of "$1" | cut -f1 | grep -qxF -- "$2"
}

has_numbered_section() { # file number
  headings_of "$1" | cut -f2 | grep -qE "^$2[. ]"
}

# A heading that starts with the phrase, or whose text (numbering dropped)
# the phrase starts with, case-insensitively.
has_heading_phrase() { # file phrase
  local phrase=${2,,} text
  while IFS= read -r text; do
    text=${text,,}
    text=${text#[0-9]*. }
    if [[ $text == "$phrase"* || $phrase == "$text" || $phrase == "$text "* ]]; then
      return 0
    fi
  done < <(headings_of "$1" | cut -f2)
  return 1
}

# 1. References docs/<file>[#anchor], not part of a longer path (tests/docs/...).
n_references=0
while IFS=$'\t' read -r file line reference rest; do
  n_references=$((n_references + 1))
  path=${reference%%#*}
  anchor=
  [[ $reference == *'#'* ]] && anchor=${reference#*#}
  [[ -z $anchor ]] && while [[ $path == *. ]]; do path=${path%.}; done
  if [[ ! -e $path ]]; then
    fail "$file:$line: refers to $path, which does not exist"
    continue
  fi
  [[ -f $path && $path == *.md ]] || continue
  if [[ -n $anchor ]] && ! has_anchor "$path" "$anchor"; then
    fail "$file:$line: refers to $path#$anchor, but $path has no heading of that anchor"
  fi
  if [[ $rest =~ ^\ section\ ([0-9]+) ]] && ! has_numbered_section "$path" "${BASH_REMATCH[1]}"; then
    fail "$file:$line: refers to $path section ${BASH_REMATCH[1]}, but $path has no heading numbered ${BASH_REMATCH[1]}"
  fi
  if [[ $rest =~ ^,\ ([A-Z][A-Za-z0-9\ \'-]*[A-Za-z0-9]) ]] && ! has_heading_phrase "$path" "${BASH_REMATCH[1]}"; then
    fail "$file:$line: refers to $path, ${BASH_REMATCH[1]}, but $path has no heading '${BASH_REMATCH[1]}'"
  fi
done < <(
  ((${#reference_files[@]} > 0)) && awk '
    BEGIN { pattern = "(^|[^A-Za-z0-9_./-])docs/[A-Za-z0-9_./-]+(#[A-Za-z0-9_-]+)?" }
    {
      line = $0
      while (match(line, pattern)) {
        found = substr(line, RSTART, RLENGTH)
        line = substr(line, RSTART + RLENGTH)
        if (substr(found, 1, 5) != "docs/") found = substr(found, 2)
        print FILENAME "\t" FNR "\t" found "\t" line
      }
    }' "${reference_files[@]}"
)

# 2. Relative markdown links, outside fenced code and inline code spans.
n_links=0
markdown_files=()
for file in "${reference_files[@]}"; do
  [[ $file == *.md ]] && markdown_files+=("$file")
done
while IFS=$'\t' read -r file line target; do
  n_links=$((n_links + 1))
  target=${target#<}
  target=${target%>}
  target=${target%% \"*}
  case $target in
  [a-zA-Z]*:*) continue ;; # https:, mailto:
  esac
  path=${target%%#*}
  anchor=
  [[ $target == *'#'* ]] && anchor=${target#*#}
  if [[ -z $path ]]; then
    resolved=$file
  else
    directory=$(dirname "$file")
    resolved=$(realpath -m --relative-to="$root" "$root/$directory/$path")
    case $resolved in
    .. | ../*)
      fail "$file:$line: links to $path, which is outside the repository"
      continue
      ;;
    esac
    if [[ ! -e $resolved ]]; then
      fail "$file:$line: links to $path ($resolved), which does not exist"
      continue
    fi
  fi
  if [[ -n $anchor && -f $resolved && $resolved == *.md ]] && ! has_anchor "$resolved" "$anchor"; then
    fail "$file:$line: links to $path#$anchor, but $resolved has no heading of that anchor"
  fi
done < <(
  ((${#markdown_files[@]} > 0)) && awk '
    FNR == 1 { fenced = 0 }
    /^[ ]*(```|~~~)/ { fenced = !fenced; next }
    fenced { next }
    {
      line = $0
      gsub(/`[^`]*`/, "", line)
      while (match(line, /\]\([^) ]+( "[^"]*")?\)/)) {
        target = substr(line, RSTART + 2, RLENGTH - 3)
        line = substr(line, RSTART + RLENGTH)
        print FILENAME "\t" FNR "\t" target
      }
    }' "${markdown_files[@]}"
)

# 3. The briefing files outside the repository, named anywhere.
briefing_pattern='(^|[^A-Za-z0-9_])(DESIGN|CLOSED_FORM|CONVENTIONS)[.]md'
while IFS= read -r hit; do
  location=${hit%%:*}
  rest=${hit#*:}
  number=${rest%%:*}
  text=${rest#*:}
  [[ $text =~ (DESIGN|CLOSED_FORM|CONVENTIONS)[.]md ]]
  fail "${location#./}:$number: names ${BASH_REMATCH[0]}, a document that is not in the repository (use docs/)"
done < <(list_files | xargs -0 -r grep -HInE -- "$briefing_pattern" 2>/dev/null)

if ((failures > 0)); then
  echo "check_doc_references: $failures problem(s) in $root"
  exit 1
fi
echo "check_doc_references: $n_references docs/ references and $n_links markdown links in ${#reference_files[@]} files resolve; no briefing file is named"
exit 0
