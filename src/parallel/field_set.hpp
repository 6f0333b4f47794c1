#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace tribosph::parallel {

/// A set of per-particle arrays of one owner (e.g. a Simulation's state, tags and spring
/// anchors), moved together: a particle is packed into one row of doubles (integers and tags
/// convert exactly), unpacked at another index, or kept by a selection. This is how particles
/// migrate between ranks, how ghosts are filled and how a restart puts its rows in place.
class FieldSet {
  public:
    /// An array of any element type and allocator (std::vector<T, A>).
    template <class T, class A>
    void add(std::vector<T, A>& v) {
        using V = std::vector<T, A>;
        fields_.push_back(Field{&v, &get<V>, &set<V>, &resize<V>, &select<V>, &size_of<V>});
    }
    /// An array that is only read (the source of a restore): never written.
    template <class T, class A>
    void add_read_only(const std::vector<T, A>& v) {
        using V = std::vector<T, A>;
        read_only_ = true;
        fields_.push_back(
            Field{const_cast<V*>(&v), &get<V>, &set<V>, &resize<V>, &select<V>, &size_of<V>});
    }

    /// Doubles per particle.
    std::size_t width() const { return fields_.size(); }
    /// Particles (the length of the first array).
    std::size_t size() const { return fields_.empty() ? 0 : fields_[0].size(fields_[0].v); }
    /// Appends particle i's row to `out`.
    void pack(std::size_t i, std::vector<double>& out) const {
        for (const Field& f : fields_) out.push_back(f.get(f.v, i));
    }
    /// Sets particle i from the row at `row` (width() values).
    void unpack(std::size_t i, const double* row) const {
        check_writable();
        for (std::size_t k = 0; k < fields_.size(); ++k) fields_[k].set(fields_[k].v, i, row[k]);
    }
    /// Sets particle `to` from particle `i` of `from`, a set of the same arrays' types in the
    /// same order (no row buffer).
    void assign(std::size_t to, const FieldSet& from, std::size_t i) const {
        check_writable();
        for (std::size_t k = 0; k < fields_.size(); ++k)
            fields_[k].set(fields_[k].v, to, from.fields_[k].get(from.fields_[k].v, i));
    }
    void resize(std::size_t n) const {
        check_writable();
        for (const Field& f : fields_) f.resize(f.v, n);
    }
    /// Keeps the particles `keep` (indices), in that order: new[k] = old[keep[k]].
    void select(const std::vector<std::size_t>& keep) const {
        check_writable();
        for (const Field& f : fields_) f.select(f.v, keep);
    }

  private:
    void check_writable() const {
        if (read_only_) throw std::logic_error("FieldSet: writing to read-only arrays");
    }
    template <class V>
    static double get(const void* v, std::size_t i) {
        using T = typename V::value_type;
        const T x = (*static_cast<const V*>(v))[i];
        if constexpr (std::is_enum_v<T>)
            return static_cast<double>(static_cast<std::underlying_type_t<T>>(x));
        else
            return static_cast<double>(x);
    }
    template <class V>
    static void set(void* v, std::size_t i, double x) {
        using T = typename V::value_type;
        auto& vec = *static_cast<V*>(v);
        if constexpr (std::is_enum_v<T>)
            vec[i] = static_cast<T>(static_cast<std::underlying_type_t<T>>(x));
        else
            vec[i] = static_cast<T>(x);
    }
    template <class V>
    static void resize(void* v, std::size_t n) {
        static_cast<V*>(v)->resize(n);
    }
    template <class V>
    static void select(void* v, const std::vector<std::size_t>& keep) {
        auto& vec = *static_cast<V*>(v);
        V kept(keep.size());
        for (std::size_t k = 0; k < keep.size(); ++k) kept[k] = vec[keep[k]];
        vec.swap(kept);
    }
    template <class V>
    static std::size_t size_of(const void* v) {
        return static_cast<const V*>(v)->size();
    }

    struct Field {
        void* v;
        double (*get)(const void*, std::size_t);
        void (*set)(void*, std::size_t, double);
        void (*resize)(void*, std::size_t);
        void (*select)(void*, const std::vector<std::size_t>&);
        std::size_t (*size)(const void*);
    };
    std::vector<Field> fields_;
    bool read_only_ = false;
};

}  // namespace tribosph::parallel
