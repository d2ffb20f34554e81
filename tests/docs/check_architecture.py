#!/usr/bin/python3
"""docs/architecture.md names only what exists (ctest docs_architecture).

Outside its "The batch engine" section (whose names its own tests keep), every `name` in
backticks must occur as a word in the sources (include/, src/, tools/, fuzz/, bench/), every
`file` must exist, and each kernel of the "Formula → file" table must be defined in the file
its row names. Prints each mismatch; exit 1 if there is one.

Usage: check_architecture.py [SOURCE_DIR]
"""
import os
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '..', '..')
doc = open(os.path.join(root, 'docs', 'architecture.md'), encoding='utf-8').read()
start = doc.index('## The batch engine')
end = doc.index('\n## ', start + 1)
text = re.sub(r'```.*?```', '', doc[:start] + doc[end:], flags=re.S)

sources = []
for top in ('include', 'src', 'tools', 'fuzz', 'bench'):
    for d, _, files in os.walk(os.path.join(root, top)):
        for f in files:
            if f.endswith(('.hpp', '.cpp', '.h', '.txt', '.cmake', '.py')):
                sources.append(open(os.path.join(d, f), encoding='utf-8', errors='replace').read())
corpus = '\n'.join(sources)
places = ['', 'include/', 'include/rotkit/', 'include/rotkit/detail/', 'include/rotkit/detail/kernels/',
          'tools/rotkit/', 'src/batch/', 'docs/']

bad = []
for span in sorted(set(re.findall(r'`([^`\n]+)`', text))):
    for tok in re.findall(r'[A-Za-z_][A-Za-z0-9_./]*', span):
        tok = tok.rstrip('.')
        if re.search(r'\.(hpp|cpp|md|py)$', tok) or tok.endswith('/'):
            if not any(os.path.exists(os.path.join(root, p + tok.rstrip('/'))) for p in places):
                bad.append(f'no file {tok!r} (in `{span}`)')
        elif len(tok) >= 3:
            pattern = r'\b' + re.escape(tok) + ('' if tok.endswith('_') else r'\b')  # `dd_*`: a prefix
            if not re.search(pattern, corpus):
                bad.append(f'no name {tok!r} in the sources (in `{span}`)')

table = doc[doc.index('## Formula → file'):]
for row in table.splitlines():
    cells = [c.strip() for c in row.strip().strip('|').split('|')]
    if len(cells) != 3 or not cells[2].startswith('`'):
        continue
    path = os.path.join(root, 'include/rotkit/detail', re.match(r'`([^`]+)`', cells[2]).group(1))
    src = open(path, encoding='utf-8').read()
    for k in re.findall(r'`([^`]+)`', cells[1]):
        k = k.rstrip('*')
        if not re.search(r'\b' + re.escape(k) + r'\w*\s*[(<{]', src):
            bad.append(f'kernel {k!r} is not defined in {os.path.relpath(path, root)}')

for b in bad:
    print('docs/architecture.md:', b)
print(f'{len(bad)} mismatches')
sys.exit(1 if bad else 0)
