#!/usr/bin/env python3
"""Checks that the #include lines of urbanray's sources agree with their CMake targets.

Every module (src/<module>/, one `urbanray_module(...)` library each) must link directly what
its files include, and may only include and link modules that come before it in the pipeline
order (the order of the `add_subdirectory(src/<module>)` lines in the top-level
CMakeLists.txt). That keeps the layering honest: a module that compiles today because a
dependency happens to bring another module or library along, or that reaches forward into a
later stage, fails here instead of in a later refactoring. The rules:

  1. a file including "<other>/x.h" of another module: its target links urbanray::<other>;
  2. a module neither includes nor links a module that comes after it in the pipeline order;
  3. every urbanray::<other> a module links is included by at least one of its files;
  4. a file including a third-party header (tbb/, embree3/, pugixml.hpp, ...): its target links
     that library's CMake target itself (a PUBLIC dependency of a linked module does not count).

The programs and libraries in apps/ and tools/ are checked for rules 1 and 4 (they may include
any module, but must link it). tests/ and bench/ are not checked. Only a file's own #include
lines count (those inside #if blocks too), so a header reached through the module's own
headers is fine. Prints one `path:line: message` per violation and exits 1, or prints a
one-line summary and exits 0. Standard library only; run by CTest
(ModuleDependencies.EveryIncludeIsLinkedAndInOrder).
"""

import argparse
import os
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

# Third-party headers and the CMake target a file including them must link: (prefix, target)
# where a prefix ending in "/" matches a folder and any other prefix the whole include path.
THIRD_PARTY_HEADERS = [
    ("tbb/", "TBB::tbb"),
    ("oneapi/tbb/", "TBB::tbb"),
    ("oneapi/tbb.h", "TBB::tbb"),
    ("embree3/", "embree"),
    ("pugixml.hpp", "pugixml::pugixml"),
    ("pugiconfig.hpp", "pugixml::pugixml"),
    ("nlohmann/", "nlohmann_json::nlohmann_json"),
    ("png.h", "PNG::PNG"),
    ("GLFW/", "glfw"),
    ("GL/", "OpenGL::GL"),
    ("CLI/", "CLI11::CLI11"),
]

SOURCE_SUFFIXES = {".h", ".hh", ".hpp", ".hxx", ".c", ".cc", ".cpp", ".cxx", ".inc", ".ipp",
                   ".tpp"}

# urbanray_module's dependency keywords (cmake/UrbanrayTarget.cmake).
MODULE_DEPENDENCY_KEYWORDS = ("PUBLIC_DEPS", "PRIVATE_DEPS")
# Words of target_link_libraries that are not libraries.
LINK_KEYWORDS = {"PUBLIC", "PRIVATE", "INTERFACE", "LINK_PUBLIC", "LINK_PRIVATE",
                 "LINK_INTERFACE_LIBRARIES", "debug", "optimized", "general"}
ADD_LIBRARY_KEYWORDS = {"STATIC", "SHARED", "MODULE", "OBJECT", "INTERFACE", "EXCLUDE_FROM_ALL"}

INCLUDE_LINE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
CMAKE_VARIABLE = re.compile(r"\$\{([A-Za-z0-9_.+-]+)\}")
GENERATOR_EXPRESSION = re.compile(r"\$<[^:>]+:([^>]*)>")


@dataclass
class Violation:
    path: str
    line: int
    message: str

    def __str__(self):
        return f"{self.path}:{self.line}: {self.message}"


@dataclass
class CMakeArgument:
    value: str
    line: int


@dataclass
class CMakeCommand:
    name: str
    line: int
    arguments: list


@dataclass
class Link:
    """One library a target links, where its CMake file names it."""
    target: str
    path: str
    line: int


@dataclass
class Include:
    path: str  # the file holding the #include line, relative to the root
    line: int
    spelling: str  # as written: <tbb/parallel_for.h> or "mesh/mesh.h"
    header: str  # the path inside the brackets or quotes


@dataclass
class Target:
    name: str  # the CMake target: urbanray_mesh, urbanray
    cmake_path: str  # the CMakeLists.txt that defines it, relative to the root
    cmake_line: int
    module: str = None  # the module name for a src/<module> library, else None
    include_prefix: str = None  # "texture_generator/" for a library of tools/texture_generator
    links: list = field(default_factory=list)
    files: list = field(default_factory=list)  # relative to the root

    def linked_targets(self):
        return {link.target for link in self.links}


# --- CMake reading ---------------------------------------------------------------------------

def blank_out(text):
    """The text with everything but newlines replaced by spaces (keeps line numbers)."""
    return "".join("\n" if character == "\n" else " " for character in text)


def bracket_length(text, start):
    """The '=' count of a bracket opening "[==[" at start, or None where there is none."""
    if start >= len(text) or text[start] != "[":
        return None
    end = start + 1
    while end < len(text) and text[end] == "=":
        end += 1
    if end < len(text) and text[end] == "[":
        return end - start - 1
    return None


def strip_cmake_comments(text):
    """Replaces CMake comments (# to the end of the line, #[[ ... ]]) by spaces."""
    result = []
    position = 0
    while position < len(text):
        character = text[position]
        if character == '"':
            end = position + 1
            while end < len(text) and text[end] != '"':
                end += 2 if text[end] == "\\" else 1
            result.append(text[position:end + 1])
            position = end + 1
        elif character == "[" and bracket_length(text, position) is not None:
            equals = bracket_length(text, position)
            closing = "]" + "=" * equals + "]"
            end = text.find(closing, position)
            end = len(text) if end < 0 else end + len(closing)
            result.append(text[position:end])
            position = end
        elif character == "#":
            equals = bracket_length(text, position + 1)
            if equals is not None:
                closing = "]" + "=" * equals + "]"
                end = text.find(closing, position)
                end = len(text) if end < 0 else end + len(closing)
            else:
                end = text.find("\n", position)
                end = len(text) if end < 0 else end
            result.append(blank_out(text[position:end]))
            position = end
        else:
            result.append(character)
            position += 1
    return "".join(result)


def read_cmake_arguments(text, position, line):
    """The arguments of a command whose '(' is just before position, up to its ')'.

    Returns (arguments, position after the ')', line there). Nested parentheses (as in if())
    are skipped; quoted arguments lose their quotes."""
    arguments = []
    depth = 1
    while position < len(text):
        character = text[position]
        if character == "\n":
            line += 1
            position += 1
        elif character.isspace():
            position += 1
        elif character == "(":
            depth += 1
            position += 1
        elif character == ")":
            depth -= 1
            position += 1
            if depth == 0:
                return arguments, position, line
        elif character == '"':
            end = position + 1
            while end < len(text) and text[end] != '"':
                end += 2 if text[end] == "\\" else 1
            value = text[position + 1:end]
            arguments.append(CMakeArgument(value, line))
            line += value.count("\n")
            position = end + 1
        elif character == "[" and bracket_length(text, position) is not None:
            equals = bracket_length(text, position)
            closing = "]" + "=" * equals + "]"
            end = text.find(closing, position)
            end = len(text) if end < 0 else end
            value = text[position + equals + 2:end]
            arguments.append(CMakeArgument(value, line))
            line += value.count("\n")
            position = end + len(closing)
        else:
            end = position
            while end < len(text) and not text[end].isspace() and text[end] not in '()"':
                end += 1
            arguments.append(CMakeArgument(text[position:end], line))
            position = end
    return arguments, position, line


def parse_cmake_commands(text):
    """Every command invocation of a CMake file, in order, with the line of each argument."""
    text = strip_cmake_comments(text)
    commands = []
    position = 0
    line = 1
    identifier = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
    while position < len(text):
        character = text[position]
        if character == "\n":
            line += 1
            position += 1
            continue
        match = identifier.match(text, position)
        if not match:
            position += 1
            continue
        name = match.group(0)
        command_line = line
        position = match.end()
        while position < len(text) and text[position] in " \t":
            position += 1
        if position < len(text) and text[position] == "(":
            arguments, position, line = read_cmake_arguments(text, position + 1, line)
            commands.append(CMakeCommand(name.lower(), command_line, arguments))
    return commands


def expand_variables(commands):
    """The commands with ${VAR} replaced where set()/list(APPEND) in the same file define VAR,
    and semicolon lists and generator expressions ($<CONFIG:Debug:x>) split into items."""
    variables = {}
    expanded_commands = []
    for command in commands:
        arguments = []
        for argument in command.arguments:
            value = CMAKE_VARIABLE.sub(
                lambda match: ";".join(variables.get(match.group(1), [match.group(0)])),
                argument.value)
            value = GENERATOR_EXPRESSION.sub(lambda match: match.group(1), value)
            for item in value.split(";"):
                if item:
                    arguments.append(CMakeArgument(item, argument.line))
        expanded = CMakeCommand(command.name, command.line, arguments)
        expanded_commands.append(expanded)
        values = [argument.value for argument in arguments]
        if command.name == "set" and values:
            variables[values[0]] = [value for value in values[1:] if value != "PARENT_SCOPE"]
        elif command.name == "list" and len(values) >= 2 and values[0] == "APPEND":
            variables.setdefault(values[1], []).extend(values[2:])
    return expanded_commands


def read_cmake_file(root, relative_path):
    text = (root / relative_path).read_text(encoding="utf-8", errors="replace")
    return expand_variables(parse_cmake_commands(text))


def canonical_target_name(name):
    """urbanray_mesh and urbanray::mesh are the same target; other names stay as written."""
    if name.startswith("urbanray_"):
        return "urbanray::" + name[len("urbanray_"):]
    return name


def split_keyword_arguments(arguments, keywords):
    """{keyword: [arguments after it up to the next keyword]} for a cmake_parse_arguments call."""
    groups = {}
    current = None
    for argument in arguments:
        if argument.value in keywords:
            current = argument.value
            groups.setdefault(current, [])
        elif current is not None:
            groups[current].append(argument)
    return groups


def read_module_keywords(root):
    """The keywords urbanray_module takes, from its cmake_parse_arguments call."""
    helper = "cmake/UrbanrayTarget.cmake"
    commands = read_cmake_file(root, helper)
    inside_module_function = False
    for command in commands:
        values = [argument.value for argument in command.arguments]
        if command.name == "function":
            inside_module_function = bool(values) and values[0] == "urbanray_module"
        elif command.name == "endfunction":
            inside_module_function = False
        elif inside_module_function and command.name == "cmake_parse_arguments":
            # cmake_parse_arguments(PREFIX OPTIONS ONE_VALUE MULTI_VALUE ARGS...): the keyword
            # lists are the three after the prefix, each a ;-list (already split) or "".
            keywords = {value for value in values[1:] if not value.startswith("${")}
            missing = [keyword for keyword in MODULE_DEPENDENCY_KEYWORDS if keyword not in keywords]
            if missing:
                sys.exit(f"{helper}: urbanray_module takes no {', '.join(missing)}; "
                         "update check-module-dependencies.py")
            return keywords
    sys.exit(f"{helper}: no cmake_parse_arguments in function(urbanray_module)")


def read_pipeline_order(root):
    """[(module, line)] in the order of the add_subdirectory(src/<module>) lines."""
    order = []
    for command in read_cmake_file(root, "CMakeLists.txt"):
        if command.name != "add_subdirectory" or not command.arguments:
            continue
        directory = command.arguments[0].value.rstrip("/")
        if directory.startswith("src/") and directory.count("/") == 1:
            order.append((directory[len("src/"):], command.line))
    return order


def links_of_target_link_libraries(command, target_names, cmake_path):
    """The libraries a target_link_libraries(<target> ...) command adds, when its target is
    one of target_names, else []."""
    if not command.arguments:
        return []
    if canonical_target_name(command.arguments[0].value) not in target_names:
        return []
    return [Link(canonical_target_name(argument.value), cmake_path, argument.line)
            for argument in command.arguments[1:] if argument.value not in LINK_KEYWORDS]


def read_module_target(root, module, module_keywords):
    """The target of src/<module>/CMakeLists.txt, or (None, violation) where it defines none."""
    cmake_path = f"src/{module}/CMakeLists.txt"
    if not (root / cmake_path).is_file():
        return None, Violation("CMakeLists.txt", 1, f"src/{module} has no CMakeLists.txt")
    target = None
    commands = read_cmake_file(root, cmake_path)
    for command in commands:
        if command.name == "urbanray_module" and command.arguments:
            if command.arguments[0].value != module:
                return None, Violation(cmake_path, command.line,
                                       f"urbanray_module({command.arguments[0].value}) in "
                                       f"src/{module}: the name must be the folder's, {module}")
            target = Target(f"urbanray_{module}", cmake_path, command.line, module=module)
            groups = split_keyword_arguments(command.arguments[1:], module_keywords)
            for keyword in MODULE_DEPENDENCY_KEYWORDS:
                for argument in groups.get(keyword, []):
                    target.links.append(Link(canonical_target_name(argument.value), cmake_path,
                                             argument.line))
    if target is None:
        return None, Violation(cmake_path, 1, f"no urbanray_module({module} ...) call")
    for command in commands:
        if command.name == "target_link_libraries":
            target.links += links_of_target_link_libraries(command, {"urbanray::" + module},
                                                           cmake_path)
    return target, None


# --- Sources ---------------------------------------------------------------------------------

def is_source_file(path):
    suffix = path.suffix
    if suffix == ".in":  # configure_file templates, such as core/version.h.in
        suffix = Path(path.stem).suffix
    return suffix in SOURCE_SUFFIXES


def source_files_under(root, directory, recursive=True):
    """The source files of a folder (relative to the root, sorted)."""
    base = root / directory
    if recursive:
        candidates = [Path(folder) / name for folder, _, names in os.walk(base) for name in names]
    else:
        candidates = [entry for entry in base.iterdir() if entry.is_file()]
    return sorted(path.relative_to(root).as_posix() for path in candidates if is_source_file(path))


def starts_raw_string(text, position):
    """Whether the R at position opens a raw string literal: R"(...)", u8R"(...)", LR"(...)"."""
    start = position
    while start > 0 and (text[start - 1].isalnum() or text[start - 1] == "_"):
        start -= 1
    return text[start:position] in ("", "u8", "u", "U", "L")


def blank_block_comments(text):
    """The C++ text with /* */ comments blanked out (line numbers kept). Skips string and
    character literals, raw strings and // comments so that a "/*" inside them is left alone."""
    result = []
    position = 0
    length = len(text)
    while position < length:
        character = text[position]
        following = text[position + 1] if position + 1 < length else ""
        if character == "/" and following == "*":
            end = text.find("*/", position + 2)
            end = length if end < 0 else end + 2
            result.append(blank_out(text[position:end]))
            position = end
        elif character == "/" and following == "/":
            end = text.find("\n", position)
            end = length if end < 0 else end
            result.append(text[position:end])
            position = end
        elif character == "R" and following == '"' and starts_raw_string(text, position):
            opening = text.find("(", position + 2)
            if opening < 0:
                result.append(text[position:])
                break
            delimiter = text[position + 2:opening]
            end = text.find(")" + delimiter + '"', opening)
            end = length if end < 0 else end + len(delimiter) + 2
            result.append(text[position:end])
            position = end
        elif character in "\"'":
            previous = text[position - 1] if position > 0 else ""
            if character == "'" and (previous.isalnum() or previous == "_"):
                # A digit separator (1'000) or the end of a prefixed literal: not a quote.
                result.append(character)
                position += 1
                continue
            end = position + 1
            while end < length and text[end] != character and text[end] != "\n":
                end += 2 if text[end] == "\\" else 1
            result.append(text[position:end + 1])
            position = end + 1
        else:
            result.append(character)
            position += 1
    return "".join(result)


def read_includes(root, relative_path):
    """Every #include line of a file, those inside #if/#ifdef blocks included."""
    text = (root / relative_path).read_text(encoding="utf-8", errors="replace")
    includes = []
    for number, line in enumerate(blank_block_comments(text).splitlines(), start=1):
        match = INCLUDE_LINE.match(line)
        if match:
            opening, header = match.groups()
            closing = ">" if opening == "<" else '"'
            includes.append(Include(relative_path, number, opening + header + closing, header))
    return includes


def third_party_target(header):
    """The CMake target of a third-party header, or None."""
    for prefix, target in THIRD_PARTY_HEADERS:
        if prefix.endswith("/") and header.startswith(prefix):
            return target
        if header == prefix:
            return target
    return None


def resolve_relative_header(root, include):
    """For "x.h" or "../other/x.h": the header's path relative to the root, where it exists
    beside the including file; else None."""
    if "/" in include.header and not include.header.startswith("."):
        return None
    candidate = Path(os.path.normpath((root / include.path).parent / include.header))
    if candidate.is_file() and candidate.is_relative_to(root):
        return candidate.relative_to(root).as_posix()
    return None


def included_module(root, include, modules):
    """The module a file includes a header of ("mesh" for "mesh/mesh.h"), or None."""
    relative = resolve_relative_header(root, include)
    if relative is not None:
        parts = relative.split("/")
        if len(parts) >= 3 and parts[0] == "src" and parts[1] in modules:
            return parts[1]
        return None
    first = include.header.split("/")[0]
    if "/" in include.header and first in modules:
        return first  # generated headers (core/version.h) too: the folder names the module
    return None


def included_tool_library(include, tool_libraries):
    """The apps/tools library a file includes a header of, or None."""
    for library in tool_libraries:
        if include.header.startswith(library.include_prefix):
            return library
    return None


# --- apps/ and tools/ ------------------------------------------------------------------------

def cmake_files_under(root, directory):
    base = root / directory
    if not base.is_dir():
        return []
    found = [Path(folder) / "CMakeLists.txt" for folder, _, names in os.walk(base)
             if "CMakeLists.txt" in names]
    return sorted(path.relative_to(root).as_posix() for path in found)


def read_program_targets(root, cmake_path):
    """The executables and libraries a CMakeLists.txt of apps/ or tools/ defines, each with
    its links and its files (listed sources; other files of the folder go to its libraries, or
    to its executables where it has none)."""
    directory = Path(cmake_path).parent.as_posix()
    commands = read_cmake_file(root, cmake_path)
    targets = {}
    sources = {}
    aliases = {}
    for command in commands:
        if command.name not in ("add_executable", "add_library") or not command.arguments:
            continue
        values = [argument.value for argument in command.arguments]
        if "IMPORTED" in values:
            continue
        if command.name == "add_library" and len(values) >= 3 and values[1] == "ALIAS":
            aliases[canonical_target_name(values[0])] = canonical_target_name(values[2])
            continue
        name = canonical_target_name(values[0])
        target = Target(values[0], cmake_path, command.line)
        if command.name == "add_library":
            target.include_prefix = Path(directory).name + "/"
        targets[name] = target
        sources[name] = {os.path.normpath(value) for value in values[1:]
                         if value not in ADD_LIBRARY_KEYWORDS and value != "WIN32"}
    for command in commands:
        if command.name == "target_link_libraries" and command.arguments:
            name = canonical_target_name(command.arguments[0].value)
            name = aliases.get(name, name)
            if name in targets:
                targets[name].links += links_of_target_link_libraries(command, {name},
                                                                      cmake_path)
    libraries = [name for name, target in targets.items() if target.include_prefix]
    owners_of_unlisted = libraries or list(targets)
    for relative_path in source_files_under(root, directory, recursive=False):
        file_name = os.path.normpath(Path(relative_path).relative_to(directory).as_posix())
        owners = [name for name in targets if file_name in sources[name]] or owners_of_unlisted
        for name in owners:
            targets[name].files.append(relative_path)
    return list(targets.values())


# --- The rules -------------------------------------------------------------------------------

def check_module(root, target, position, modules, order, counts):
    """Rules 1-4 for one src/<module> library."""
    violations = []
    module = target.module
    linked = target.linked_targets()
    included_modules = set()
    for relative_path in target.files:
        counts["files"] += 1
        for include in read_includes(root, relative_path):
            library = third_party_target(include.header)
            if library is not None:
                counts["includes"] += 1
                if library not in linked:
                    violations.append(Violation(
                        include.path, include.line,
                        f"includes {include.spelling} ({library}) but {target.name} does not "
                        f"link {library} directly ({target.cmake_path})"))
                continue
            other = included_module(root, include, modules)
            if other is None:
                continue
            counts["includes"] += 1
            if other == module:
                continue
            included_modules.add(other)
            if position[other] > position[module]:
                violations.append(Violation(
                    include.path, include.line,
                    f"includes {include.spelling}, but {other} comes after {module} in the "
                    f"pipeline order (CMakeLists.txt:{order[other]} after :{order[module]})"))
            elif "urbanray::" + other not in linked:
                violations.append(Violation(
                    include.path, include.line,
                    f"includes {include.spelling} but {target.name} does not link "
                    f"urbanray::{other} ({target.cmake_path})"))
    for link in target.links:
        if not link.target.startswith("urbanray::"):
            continue
        other = link.target[len("urbanray::"):]
        if other == module:
            continue
        if other not in modules:
            violations.append(Violation(
                link.path, link.line,
                f"{target.name} links {link.target}, which is not a module of the pipeline "
                "(no add_subdirectory(src/" + other + ") in CMakeLists.txt)"))
        elif position[other] > position[module]:
            violations.append(Violation(
                link.path, link.line,
                f"{target.name} links {link.target}, but {other} comes after {module} in the "
                f"pipeline order (CMakeLists.txt:{order[other]} after :{order[module]})"))
        elif other not in included_modules:
            violations.append(Violation(
                link.path, link.line,
                f"{target.name} links {link.target} but none of its files include "
                f"\"{other}/...\""))
    return violations


def check_program_target(root, target, modules, tool_libraries, counts):
    """Rules 1 and 4 for a program or library of apps/ or tools/: it links what it includes."""
    violations = []
    linked = target.linked_targets()
    for relative_path in target.files:
        counts["files"] += 1
        for include in read_includes(root, relative_path):
            library = third_party_target(include.header)
            if library is None:
                other = included_module(root, include, modules)
                if other is not None:
                    library = "urbanray::" + other
                else:
                    tool_library = included_tool_library(include, tool_libraries)
                    if tool_library is None or tool_library is target:
                        continue
                    library = canonical_target_name(tool_library.name)
            counts["includes"] += 1
            if library not in linked:
                violations.append(Violation(
                    include.path, include.line,
                    f"includes {include.spelling} but {target.name} does not link {library} "
                    f"directly ({target.cmake_path})"))
    return violations


def unordered_module_folders(root, modules):
    """src/ folders with a CMakeLists.txt that the top-level CMakeLists.txt does not add."""
    violations = []
    for entry in sorted((root / "src").iterdir()):
        if entry.is_dir() and (entry / "CMakeLists.txt").is_file() and entry.name not in modules:
            violations.append(Violation(
                f"src/{entry.name}/CMakeLists.txt", 1,
                f"module {entry.name} is not in the pipeline order (no "
                f"add_subdirectory(src/{entry.name}) in CMakeLists.txt)"))
    return violations


def check(root):
    """(violations, counts) for the tree at root."""
    counts = {"modules": 0, "files": 0, "includes": 0}
    module_keywords = read_module_keywords(root)
    pipeline = read_pipeline_order(root)
    order = dict(pipeline)  # module -> line of its add_subdirectory
    modules = set(order)
    position = {module: index for index, (module, _) in enumerate(pipeline)}
    violations = unordered_module_folders(root, modules)
    for module, _ in pipeline:
        target, problem = read_module_target(root, module, module_keywords)
        if problem is not None:
            violations.append(problem)
            continue
        counts["modules"] += 1
        target.files = source_files_under(root, f"src/{module}")
        violations += check_module(root, target, position, modules, order, counts)

    program_targets = []
    for directory in ("apps", "tools"):
        for cmake_path in cmake_files_under(root, directory):
            program_targets += read_program_targets(root, cmake_path)
    tool_libraries = [target for target in program_targets if target.include_prefix]
    for target in program_targets:
        violations += check_program_target(root, target, modules, tool_libraries, counts)
    return violations, counts


def default_root():
    return Path(__file__).resolve().parent.parent


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", type=Path, default=default_root(),
                        help="the repository root (default: the script's ../)")
    arguments = parser.parse_args()
    root = arguments.root.resolve()
    if not (root / "CMakeLists.txt").is_file() or not (root / "src").is_dir():
        sys.exit(f"{root}: not the urbanray repository root (no CMakeLists.txt and src/)")

    violations, counts = check(root)
    summary = (f"modules: {counts['modules']}, files: {counts['files']}, "
               f"includes checked: {counts['includes']}")
    if violations:
        violations.sort(key=lambda violation: (violation.path, violation.line, violation.message))
        for violation in violations:
            print(violation)
        print(f"{summary}, {len(violations)} violations", file=sys.stderr)
        return 1
    print(f"{summary}, no violations")
    return 0


if __name__ == "__main__":
    sys.exit(main())
