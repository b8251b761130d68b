#!/usr/bin/env python3
"""Counts the declarations of hvsa's public API: every declaration written in
include/hvsa/*.h that a user can name (namespace-scope functions, types,
aliases, variables and enumerators, and the public members of public
classes). Detail namespaces, private members, comments and implicit
declarations do not count. Uses clang-14's AST, so the count does not depend
on formatting.

  /usr/bin/python3 scripts/count_public_api.py [--list]
"""
import glob
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KINDS = {
    "FunctionDecl", "CXXMethodDecl", "CXXConstructorDecl", "CXXConversionDecl",
    "FunctionTemplateDecl", "CXXRecordDecl", "ClassTemplateDecl", "EnumDecl",
    "EnumConstantDecl", "FieldDecl", "VarDecl", "TypeAliasDecl", "TypedefDecl",
    "TypeAliasTemplateDecl",
}


def ast(headers):
    cmd = ["clang++-14", "-std=c++20", "-fsyntax-only", "-Xclang", "-ast-dump=json",
           "-Xclang", "-ast-dump-filter=hvsa", "-I", os.path.join(ROOT, "include"),
           "-I", "/usr/include/eigen3", "-x", "c++", "-"]
    src = "".join('#include "%s"\n' % h for h in headers)
    out = subprocess.run(cmd, input=src, capture_output=True, text=True, check=True).stdout
    # The filter prints one JSON object per matching top-level node.
    dec = json.JSONDecoder()
    i, n = 0, len(out)
    while i < n:
        while i < n and out[i] != "{":
            i += 1
        if i >= n:
            break
        obj, i = dec.raw_decode(out, i)
        yield obj


# clang writes a node's file and line only when they differ from the node
# printed before it, so both are tracked in print order.
where = {"file": None, "line": None}


def update(part):
    part = part.get("spellingLoc", part)
    if "file" in part:
        where["file"] = part["file"]
    if "line" in part:
        where["line"] = part["line"]


def locate(node):
    update(node.get("loc", {}))
    found = where["file"], where["line"]
    update(node.get("range", {}).get("begin", {}))
    update(node.get("range", {}).get("end", {}))
    return found


def public_decls(node, file, inherited_access, seen, names, scope):
    kind = node.get("kind")
    file, line = locate(node)
    if kind == "NamespaceDecl":
        if node.get("name") in ("detail", "internal") or not node.get("name"):
            return
        scope = scope + [node.get("name", "")]
    if node.get("isImplicit"):
        return
    access = node.get("access", inherited_access)
    if access in ("private", "protected"):
        return
    ours = file and os.path.abspath(file).startswith(os.path.join(ROOT, "include", "hvsa"))
    if kind in KINDS and ours:
        # A record counts once (its forward declarations and definition are one name).
        key = (kind, "::".join(scope), node.get("name"), line, file)
        if kind == "CXXRecordDecl" and not node.get("completeDefinition"):
            key = None
        if key and key not in seen:
            seen.add(key)
            names.append("%s:%s %s %s" % (os.path.relpath(file, ROOT), line, kind,
                                         "::".join(scope + [node.get("name", "")])))
    if kind in ("CXXRecordDecl", "ClassTemplateDecl"):
        scope = scope + [node.get("name", "")]
        default = "private" if node.get("tagUsed") == "class" else "public"
        for child in node.get("inner", []):
            if child.get("kind") == "AccessSpecDecl":
                default = child.get("access")
                continue
            public_decls(child, file, default, seen, names, scope)
        return
    if kind in ("FunctionDecl", "CXXMethodDecl", "CXXConstructorDecl", "EnumConstantDecl",
                "FieldDecl", "VarDecl"):
        return  # parameters and bodies are not declarations of the API
    if kind == "EnumDecl":
        scope = scope + [node.get("name", "")]
    for child in node.get("inner", []):
        public_decls(child, file, "public", seen, names, scope)


def main():
    headers = sorted(os.path.relpath(h, os.path.join(ROOT, "include"))
                     for h in glob.glob(os.path.join(ROOT, "include", "hvsa", "*.h")))
    seen, names = set(), []
    for node in ast(headers):
        public_decls(node, None, "public", seen, names, [])
    if "--list" in sys.argv:
        for n in sorted(names):
            print(n)
    print("public declarations: %d in %d headers" % (len(names), len(headers)))


if __name__ == "__main__":
    main()
