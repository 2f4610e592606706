// The engine's sentences for people (a verdict's reasons, why an up axis was chosen, a reader's
// warnings), kept as an English template and its arguments rather than as finished text, so
// that the studio can show them in its own language with its own number forms while the CLI
// and the documents keep the English. No Qt in the engine: the studio passes its translations
// in a Language.
//
// A sentence is written as sentence("Context", "English with %1 and %2").with(args...). Qt's
// lupdate reads sentence(...) as QT_TRANSLATE_NOOP (translations/CMakeLists.txt lists the engine
// sources it scans), so every template is translated in the studio's .ts files. Arguments are
// never part of the template: a file's path, a count or a length is an argument, so that the
// template matches its translation whatever the values.
#pragma once

#include <functional>
#include <initializer_list>
#include <iosfwd>
#include <string>
#include <type_traits>
#include <vector>

namespace mrc {

// A reader's language: how templates are translated and numbers written.
struct Language {
    // (context, English template) -> the template in the reader's language, UTF-8; null: English.
    std::function<std::string(const char* context, const char* text)> translate;
    std::string decimal_point = ".";  // "," in German
    std::string group_separator;      // between thousands of a count ("." in German); none: 113662

    std::string phrase(const char* context, const char* english) const {
        return translate ? translate(context, english) : english;
    }
    // `value` with `decimals` digits after the language's decimal mark.
    std::string number(double value, int decimals) const;
    // A whole count, its thousands grouped by `group_separator`.
    std::string count(long long value) const;
};

// Qt's QString::arg for a whole list: %1 ... %9 replaced by `args` in order (a place with no
// argument is left as it is, as is a % that no digit follows).
std::string fill(const std::string& text, const std::vector<std::string>& args);
inline std::string fill(const std::string& text, std::initializer_list<std::string> args) {
    return fill(text, std::vector<std::string>(args));
}

class Message;

// One argument of a message: words that stay as they are (a path, an axis "+z", a method name,
// a command-line flag's value), a count, a number with its decimals, or another message.
struct MessageArg {
    enum class Kind { Verbatim, Count, Number, Nested };
    Kind kind = Kind::Verbatim;
    std::string text;             // Verbatim
    long long count = 0;          // Count
    double number = 0;            // Number
    int decimals = 0;             // Number: digits after the decimal mark
    std::vector<Message> nested;  // Nested: exactly one

    MessageArg(std::string words) : text(std::move(words)) {}
    MessageArg(const char* words) : text(words) {}
    template <class T, std::enable_if_t<std::is_integral_v<T>, int> = 0>
    MessageArg(T value) : kind(Kind::Count), count(static_cast<long long>(value)) {}
    MessageArg(const Message& message);
    MessageArg(Kind k, double value, int digits) : kind(k), number(value), decimals(digits) {}
    bool operator==(const MessageArg& other) const;
};

// `value` written with `decimals` digits after the decimal mark: number(0.4213, 2) -> "0.42".
inline MessageArg number(double value, int decimals) { return {MessageArg::Kind::Number, value, decimals}; }
// `value` with as many decimals as it needs, up to `digits` significant ones, as printf's %g
// writes it: significant(0.05) -> "0.05", significant(0.0333333) -> "0.03333".
MessageArg significant(double value, int digits = 4);
// A share 0..1 as a percentage number (the template writes the % sign): percent(0.953) -> "95".
inline MessageArg percent(double share, int decimals = 0) { return number(100.0 * share, decimals); }

class Message {
public:
    Message() = default;
    // Words with no translation (a plugin's own, or a document's from before messages): shown
    // as they are in every language.
    explicit Message(std::string plain) : english_(std::move(plain)) {}
    Message(std::string context, std::string english, std::vector<MessageArg> args = {})
        : context_(std::move(context)), english_(std::move(english)), args_(std::move(args)) {}

    const std::string& context() const { return context_; }  // empty: not translated
    const std::string& english() const { return english_; }  // the template, with %1 ... %9
    const std::vector<MessageArg>& args() const { return args_; }
    bool empty() const { return english_.empty(); }

    // The sentence in English, numbers with a decimal point and counts ungrouped: what the CLI
    // prints and the documents store.
    std::string text() const;
    // The sentence in `language`.
    std::string text(const Language& language) const;

    bool operator==(const Message& other) const;

private:
    std::string context_, english_;
    std::vector<MessageArg> args_;
};

// Writes the English text (the CLI's output).
std::ostream& operator<<(std::ostream& out, const Message& message);

// Each message's English text (what the CLI prints and documents store).
std::vector<std::string> englishTexts(const std::vector<Message>& messages);

// A template waiting for its arguments; see the top of this file.
struct Sentence {
    const char* context;
    const char* english;
    template <class... Args>
    Message with(Args&&... args) const {
        return Message(context, english, {MessageArg(std::forward<Args>(args))...});
    }
    operator Message() const { return Message(context, english); }
};
constexpr Sentence sentence(const char* context, const char* english) { return {context, english}; }

}  // namespace mrc
