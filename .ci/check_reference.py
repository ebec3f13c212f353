#!/usr/bin/env python3
"""check_reference.py XML_DIR - what Doxygen's own warnings miss, checked on
its XML of include/trifocal.h (docs/Doxyfile.in, GENERATE_XML):

  - every enumerator has a description (Doxygen warns about undocumented
    enums, not about their values);
  - every function returning a status lists its codes with @retval: TFT_OK,
    each name a member of tft_status, none twice, and for a function taking
    the handle p also TFT_ERR_INVALID_ARGUMENT (p NULL) and TFT_ERR_MISUSE;
  - no other function has an @retval;
  - no brief description is cut at an abbreviation ("eq. 3": Doxygen's
    autobrief ends at the first ". ").

The int functions that return a number, not a status, are named in NUMBERS:
a new one must be added there on purpose.
"""
import os
import sys
import xml.etree.ElementTree as ET

NUMBERS = {"tft_version_number", "tft_abi_version", "tft_option_count",
           "tft_status_base"}
HANDLE_CODES = ["TFT_ERR_INVALID_ARGUMENT", "TFT_ERR_MISUSE"]


def text(node):
    return "".join(node.itertext()).strip() if node is not None else ""


def members(xml_dir):
    root = ET.parse(os.path.join(xml_dir, "trifocal_8h.xml")).getroot()
    return list(root.iter("memberdef"))


def status_names(defs):
    for m in defs:
        if m.get("kind") == "enum" and m.findtext("name") == "tft_status":
            return {v.findtext("name") for v in m.iter("enumvalue")}
    sys.exit("check_reference: enum tft_status not found")


def enum_errors(defs):
    return ["enumerator %s has no description" % v.findtext("name")
            for m in defs if m.get("kind") == "enum"
            for v in m.iter("enumvalue")
            if not (text(v.find("briefdescription")) or
                    text(v.find("detaileddescription")))]


ABBREVIATIONS = ("eq.", "e.g.", "i.e.", "cf.", "Sec.", "vs.")


def brief_errors(defs):
    return ["%s: brief description cut at %r" % (node.findtext("name"), b[-12:])
            for m in defs for node in [m] + list(m.iter("enumvalue"))
            for b in [text(node.find("briefdescription"))]
            if b.endswith(ABBREVIATIONS)]


def retvals(fn):
    return [text(n) for pl in fn.iter("parameterlist")
            if pl.get("kind") == "retval" for n in pl.iter("parametername")]


def function_errors(fn, statuses):
    name, codes = fn.findtext("name"), retvals(fn)
    returns_status = text(fn.find("type")) == "int" and name not in NUMBERS
    if not returns_status:
        return ["%s: @retval on a function that returns no status" % name] \
            if codes else []
    errors = ["%s: %s is not a status code" % (name, c)
              for c in codes if c not in statuses]
    errors += ["%s: %s listed twice" % (name, c)
               for c in sorted(set(codes)) if codes.count(c) > 1]
    takes_handle = any(text(p.find("declname")) == "p" and
                       "tft_problem" in text(p.find("type"))
                       for p in fn.iter("param"))
    wanted = ["TFT_OK"] + (HANDLE_CODES if takes_handle else [])
    errors += ["%s: no @retval %s" % (name, c) for c in wanted
               if c not in codes]
    return errors


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    defs = members(sys.argv[1])
    statuses = status_names(defs)
    functions = [m for m in defs if m.get("kind") == "function"]
    errors = enum_errors(defs) + brief_errors(defs)
    for fn in functions:
        errors += function_errors(fn, statuses)
    for e in errors:
        print("check_reference: " + e, file=sys.stderr)
    if errors:
        sys.exit(1)
    enums = sum(1 for m in defs if m.get("kind") == "enum")
    print("reference: %d functions (%d return a status, every code listed), "
          "%d enums, %d macros documented" % (
              len(functions), sum(1 for f in functions if retvals(f)),
              enums, sum(1 for m in defs if m.get("kind") == "define")))


if __name__ == "__main__":
    main()
