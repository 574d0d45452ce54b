#pragma once

// What a scene may call things. Sections, the basket and blocks become PDDL objects, arms and
// tasks are named in prompts and programs beside them: every id is a PDDL name, so a scene
// that loads never fails later, after every LLM replan, as problem.syntax. Labels, colours
// and other free text go into prompts and onto the terminal: no control characters.

#include <string>
#include <string_view>

namespace nesy::world {

// What is wrong with `name` as a PDDL name, "" when nothing. The rule is the PDDL grammar's
// (<name> ::= <letter> <any char>*, <any char> a letter, digit, '-' or '_'), ASCII only:
// a strict subset of what core/pddl's lexer reads as one name token (it also takes '.', '='
// and a leading digit, which the grammar does not), so a scene's name is one token to our
// parser, to Fast Downward's and to an LLM copying it. Words of the grammar that stand
// where names do (and, or, not, imply, exists, forall, when, either, object, define,
// domain, problem) are refused, case-insensitively, like the names themselves are compared.
[[nodiscard]] std::string pddl_name_problem(std::string_view name);

// What is wrong with `text` as text for prompts and messages, "" when nothing: a control
// character (C0, DEL, C1); newlines and tabs only when `multiline`.
[[nodiscard]] std::string text_problem(std::string_view text, bool multiline = false);

// `text` fit for a one-line message: control characters (C0, DEL, C1) as \xNN or \u00NN,
// so a NUL, a BEL or an escape sequence in a file never reaches the terminal raw; past
// `max` bytes cut (at a character's start) and ended with "…", so that a 16 MB name does not
// become a 16 MB message.
[[nodiscard]] std::string shown(std::string_view text, std::size_t max = 80);

}  // namespace nesy::world
